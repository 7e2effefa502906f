id: syn-0711
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.2181554379835147, volume: 0.17307269931913022, height: 0.680580357142857}
- {id: 1, label: LEG_B, length: 0.22483915063687895, volume: 0.20722600483197887,
  height: 0.2506334459459459}
- {id: 2, label: BODY, length: 0.08380189670362392, volume: 0.16538546013617392, height: 0.6255208333333333}
- {id: 3, label: HEAD, length: 0.08979183295612247, volume: 0.1282670766527564, height: 0.8818359374999999}
- {id: 4, label: ARM_A, length: 0.1523924228108528, volume: 0.10103228640456839, height: 0.6531250000000001}
- {id: 5, label: LEG_A, length: 0.23101925890900718, volume: 0.22501647265539204,
  height: 0.25743140243902435}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
