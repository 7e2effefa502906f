id: syn-1672
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17671329386290915, volume: 0.10028229600752787,
  height: 0.7684294871794871}
- {id: 1, label: LEG_B, length: 0.20879798953542678, volume: 0.24653851324102696,
  height: 0.4687304565353346}
- {id: 2, label: BODY, length: 0.07761141492803617, volume: 0.18523995160639867, height: 0.6802413273001509}
- {id: 3, label: LOWBODY, length: 0.020053229421608754, volume: 0.01613120043016534,
  height: 0.5576923076923076}
- {id: 4, label: HEAD, length: 0.08143817274671997, volume: 0.10673477617959401, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.1986028431737726, volume: 0.1438365371689743, height: 0.7195027195027196}
- {id: 6, label: LEG_A, length: 0.23678305633152638, volume: 0.20123672536631262,
  height: 0.2411858974358974}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
