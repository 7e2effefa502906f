id: syn-0521
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18952375692798898, volume: 0.10231805929919137,
  height: 0.7971014492753623}
- {id: 1, label: LEG_B, length: 0.22931556621114088, volume: 0.258544474393531, height: 0.20866881374127755}
- {id: 2, label: BODY, length: 0.07006064699721384, volume: 0.1602156334231806, height: 0.49312523225566696}
- {id: 3, label: HEAD, length: 0.0920400903052674, volume: 0.11752021563342319, height: 0.7164855072463768}
- {id: 4, label: LEG_A, length: 0.2295361826303998, volume: 0.2627493261455525, height: 0.21321321321321327}
- {id: 5, label: ARM_A, length: 0.189523756927989, volume: 0.09865229110512129, height: 0.7971014492753623}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
