id: syn-3673
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2868088210002183, volume: 0.2409442163728568,
  height: 0.7579985119047619}
- {id: 1, label: BODY, length: 0.07531365594106952, volume: 0.17556145858488287, height: 0.5729166666666666}
- {id: 2, label: UNLABELED, length: 0.010729819963533425, volume: 0.003622313450857281,
  height: 0.6666666666666667}
- {id: 3, label: ARM_A, length: 0.1812297633556002, volume: 0.10969572567012799, height: 0.847511574074074}
- {id: 4, label: LEG_B, length: 0.21684717772543874, volume: 0.22995653223858972,
  height: 0.34399224806201545}
- {id: 5, label: LEG_A, length: 0.2290707620141398, volume: 0.24021975368268536, height: 0.23039215686274508}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
