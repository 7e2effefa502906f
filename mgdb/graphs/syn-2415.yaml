id: syn-2415
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_l+knee_raised_r+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16877554803688777, volume: 0.09931772367808964,
  height: 0.7837606837606836}
- {id: 1, label: BODY, length: 0.07313208513644609, volume: 0.1571561482400372, height: 0.6666666666666669}
- {id: 2, label: UNLABELED, length: 0.013957473247859016, volume: 0.008528454023879672,
  height: 0.7692307692307692}
- {id: 3, label: HEAD, length: 0.09195330831669586, volume: 0.13505969917816715, height: 0.8910256410256411}
- {id: 4, label: LEG_B, length: 0.24678969906967788, volume: 0.2559311521166072, height: 0.2764423076923077}
- {id: 5, label: ARM_A, length: 0.18674168104634273, volume: 0.10621801829741045,
  height: 0.8154623154623154}
- {id: 6, label: LEG_A, length: 0.21865020514609082, volume: 0.2377888044658087, height: 0.4682692307692307}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
