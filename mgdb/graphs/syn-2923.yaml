id: syn-2923
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.27003028560842207, volume: 0.22289476478708717,
  height: 0.8711288711288709}
- {id: 1, label: LEG_B, length: 0.24120783122731185, volume: 0.2409472231071466, height: 0.2549407114624505}
- {id: 2, label: BODY, length: 0.066456995614198, volume: 0.17340979080386534, height: 0.6176948051948051}
- {id: 3, label: LOWBODY, length: 0.01890780191893258, volume: 0.01879579483912074,
  height: 0.5}
- {id: 4, label: ARM_A, length: 0.1977184132214083, volume: 0.1520654136136774, height: 0.678210678210678}
- {id: 5, label: LEG_A, length: 0.20567867240972718, volume: 0.19188701284910267,
  height: 0.25649350649350655}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
