id: syn-2501
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.18048159889165025, volume: 0.1075920245398773, height: 0.8385185185185186}
- {id: 1, label: LEG_B, length: 0.24418668841733765, volume: 0.25322085889570556,
  height: 0.23958333333333334}
- {id: 2, label: BODY, length: 0.0731821487111647, volume: 0.15636503067484664, height: 0.5785185185185185}
- {id: 3, label: HEAD_UPARM, length: 0.2858055685956598, volume: 0.24777607361963191,
  height: 0.7902222222222223}
- {id: 4, label: LEG_A, length: 0.21634399538418758, volume: 0.23504601226993865,
  height: 0.40583333333333327}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
