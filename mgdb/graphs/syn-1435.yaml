id: syn-1435
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18795730563889065, volume: 0.09463986599664993,
  height: 0.8588588588588588}
- {id: 1, label: LEG_B, length: 0.22943348511902995, volume: 0.24902289223897267,
  height: 0.2738554881412024}
- {id: 2, label: BODY, length: 0.06985817073587516, volume: 0.20756560580681185, height: 0.69009009009009}
- {id: 3, label: HEAD, length: 0.09866813886310298, volume: 0.11962590731434954, height: 0.9222972972972975}
- {id: 4, label: LEG_A, length: 0.22612559400421064, volume: 0.23715801228364045,
  height: 0.2738554881412024}
- {id: 5, label: ARM_A, length: 0.18795730563889065, volume: 0.09198771635957566,
  height: 0.8596096096096095}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
