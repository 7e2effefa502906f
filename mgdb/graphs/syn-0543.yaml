id: syn-0543
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1473681074424149, volume: 0.10910492128151492, height: 0.7207347447073474}
- {id: 1, label: LEG_B, length: 0.28878728671202125, volume: 0.2413299570626445, height: 0.263285728164772}
- {id: 2, label: BODY, length: 0.08521666487251274, volume: 0.18242871298029287, height: 0.6788975864318331}
- {id: 3, label: LEG_A, length: 0.2427214603780098, volume: 0.24683474622921944, height: 0.4558414077291458}
- {id: 4, label: HEAD, length: 0.08645700107330954, volume: 0.12451833094792471, height: 0.9027397260273973}
- {id: 5, label: ARM_A, length: 0.14944947952173185, volume: 0.09578333149840361,
  height: 0.7066706372840977}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
