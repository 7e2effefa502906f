id: syn-2907
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.28786550754946816, volume: 0.2716387620497209, height: 0.23458792991563915}
- {id: 1, label: BODY_ARM, length: 0.08572935747544434, volume: 0.2139015728056824,
  height: 0.582089552238806}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.32762049157321904, volume: 0.2679857940131913,
  height: 0.8574773192859234}
- {id: 3, label: LEG_A, length: 0.2987846434018685, volume: 0.24647387113140537, height: 0.23426346528228417}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
