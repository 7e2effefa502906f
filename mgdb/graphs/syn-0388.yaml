id: syn-0388
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.087784944410338, volume: 0.07327520269236654, height: 0.710502283105023}
- {id: 1, label: BODY, length: 0.020281428848768972, volume: 0.031206975676916014,
  height: 0.773972602739726}
- {id: 2, label: LOWBODY, length: 0.0785253707503049, volume: 0.15358727244913567,
  height: 0.67053038285915}
- {id: 3, label: LEG_B, length: 0.25421420664059197, volume: 0.23910050481872416,
  height: 0.4029973071068963}
- {id: 4, label: HEAD_UPARM, length: 0.08510564768364036, volume: 0.14517362704604558,
  height: 0.8972602739726028}
- {id: 5, label: ARM_A, length: 0.20192884716045062, volume: 0.1529753709652746, height: 0.7311643835616439}
- {id: 6, label: LEG_A, length: 0.2551959588131304, volume: 0.19764417928713476, height: 0.2552926525529265}
- {id: 7, label: UNLABELED, length: 0.016963595692774888, volume: 0.007036867064402631,
  height: 0.563165905631659}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 7]
- [3, 7]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
