id: syn-0255
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2297658537329811, volume: 0.09350453172205438, height: 0.7139249639249639}
- {id: 1, label: BODY_LEGS, length: 0.4137076779030456, volume: 0.7114803625377644,
  height: 0.31758832565284173}
- {id: 2, label: HEAD, length: 0.10270072366814123, volume: 0.10392749244712991, height: 0.784920634920635}
- {id: 3, label: ARM_A, length: 0.25382574469583213, volume: 0.09108761329305137,
  height: 0.8411458333333334}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
