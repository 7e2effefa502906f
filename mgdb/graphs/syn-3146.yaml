id: syn-3146
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.26941670463703654, volume: 0.22854548206447706,
  height: 0.7908967127018091}
- {id: 1, label: LEG_B, length: 0.21435833748625846, volume: 0.23951869229604963,
  height: 0.353460972017673}
- {id: 2, label: BODY, length: 0.07650631538012859, volume: 0.18578780081731497, height: 0.5830469644902635}
- {id: 3, label: LEG_A, length: 0.245599710391066, volume: 0.24791887392159828, height: 0.22913829994164556}
- {id: 4, label: ARM_A, length: 0.19411893210551032, volume: 0.09822915090055999,
  height: 0.8456394538868764}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
