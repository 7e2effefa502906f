id: syn-3544
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2333225965642177, volume: 0.1017597087378641, height: 0.6857142857142856}
- {id: 1, label: BODY_LEGS, length: 0.38897608863696587, volume: 0.6549150485436894,
  height: 0.2996137849079026}
- {id: 2, label: HEAD, length: 0.11799559106851268, volume: 0.1329490291262136, height: 0.746943115364168}
- {id: 3, label: ARM_A, length: 0.2597057237303038, volume: 0.11037621359223301, height: 0.8232323232323232}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
