id: syn-1921
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1882784569253398, volume: 0.10900058445353596, height: 0.6683501683501684}
- {id: 1, label: LEG_B, length: 0.25971007487589126, volume: 0.25871809857782974,
  height: 0.22614379084967318}
- {id: 2, label: BODY, length: 0.07884613731771567, volume: 0.17329047340736412, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.07483159679780375, volume: 0.11835184102863823, height: 0.7715277777777777}
- {id: 4, label: LEG_A, length: 0.22369288494623268, volume: 0.23611922852133257,
  height: 0.3910628019323672}
- {id: 5, label: ARM_A, length: 0.17464084913701688, volume: 0.10451977401129944,
  height: 0.8336917562724013}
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
