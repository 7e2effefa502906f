id: syn-0365
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.18557071277901047, volume: 0.09870499052432091,
  height: 0.8504464285714286}
- {id: 1, label: LEG_B, length: 0.253223558370505, volume: 0.26263423878711306, height: 0.23378191856452712}
- {id: 2, label: BODY, length: 0.07279750234357509, volume: 0.18193303853442833, height: 0.5955026455026454}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.25895410303357225, volume: 0.21920404295641185,
  height: 0.7941798941798943}
- {id: 4, label: LEG_A, length: 0.22945412347333724, volume: 0.23752368919772587,
  height: 0.3881330309901739}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
