id: syn-3153
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l+arms_forward+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
  left_arm_pose: arms_forward
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17043151344528334, volume: 0.0998762184743927, height: 0.7942394578313253}
- {id: 1, label: BODY, length: 0.07225500052709173, volume: 0.16323688689463095, height: 0.6818524096385542}
- {id: 2, label: LEG_B, length: 0.25562314368664096, volume: 0.26636237041621535,
  height: 0.2739848282016956}
- {id: 3, label: HEAD, length: 0.08299455882219182, volume: 0.12285316416524832, height: 0.9025513819985826}
- {id: 4, label: LEG_A, length: 0.2179643817731177, volume: 0.23742843880550826, height: 0.46778418019905704}
- {id: 5, label: ARM_A, length: 0.20073140174567444, volume: 0.11024292124400432,
  height: 0.8489220038046925}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
