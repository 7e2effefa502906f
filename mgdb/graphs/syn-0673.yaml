id: syn-0673
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.21745477256450657, volume: 0.09142100033123551,
  height: 0.6812324929971989}
- {id: 1, label: BODY_LEGS, length: 0.41096449321683404, volume: 0.6902947996025174,
  height: 0.3241176470588235}
- {id: 2, label: UNLABELED, length: 0.02141154072662198, volume: 0.008722535055757978,
  height: 0.6836601307189542}
- {id: 3, label: HEAD, length: 0.09919370866557484, volume: 0.10886607044275147, height: 0.7817927170868347}
- {id: 4, label: ARM_A, length: 0.2509754848264626, volume: 0.10069559456773768, height: 0.8301960784313726}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
