id: syn-1560
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.23646678091289572, volume: 0.25834299703646435,
  height: 0.21705426356589144}
- {id: 1, label: ARM_B, length: 0.19759877700951803, volume: 0.09947171756216981,
  height: 0.7965367965367964}
- {id: 2, label: LOWBODY, length: 0.08063914365556242, volume: 0.2010050251256281,
  height: 0.5454545454545454}
- {id: 3, label: LEG_A, length: 0.23669462047008644, volume: 0.25138513078211566,
  height: 0.21392496392496393}
- {id: 4, label: BODY, length: 0.017484489622274293, volume: 0.018940858136838035,
  height: 0.6818181818181818}
- {id: 5, label: HEAD, length: 0.08319885558731983, volume: 0.10320834943950521, height: 0.8106060606060607}
- {id: 6, label: ARM_A, length: 0.14791733274234328, volume: 0.0676459219172787, height: 0.5641025641025639}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
