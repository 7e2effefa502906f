id: syn-0374
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_A, length: 0.24414460465717275, volume: 0.09537271239398898,
  height: 0.7622466216216215}
- {id: 1, label: BODY_LEGS, length: 0.41547602529639954, volume: 0.7022764469572981,
  height: 0.3605056669572798}
- {id: 2, label: HEAD_UPARM, length: 0.34037937004642765, volume: 0.202350840648713,
  height: 0.8995700245700246}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
