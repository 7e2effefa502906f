id: syn-2533
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2655995230888206, volume: 0.22934420155613194, height: 0.41071225071225065}
- {id: 1, label: ARM_A, length: 0.1382245289173201, volume: 0.1241941459799926, height: 0.7352380952380951}
- {id: 2, label: BODY, length: 0.07950165965469656, volume: 0.15294553538347538, height: 0.706074074074074}
- {id: 3, label: HEAD_UPARM, length: 0.2427777480445398, volume: 0.23801407928862545,
  height: 0.95015873015873}
- {id: 4, label: LEG_A, length: 0.2738965402946229, volume: 0.25550203779177477, height: 0.2875925925925926}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
