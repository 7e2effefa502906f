id: syn-2348
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.14909189427046535, volume: 0.11652648982819352,
  height: 0.5442260442260441}
- {id: 1, label: LEG_B, length: 0.22375969107387664, volume: 0.25706275609230106,
  height: 0.2242512783053323}
- {id: 2, label: LOWBODY, length: 0.07222482822738835, volume: 0.09805190137301416,
  height: 0.48648648648648646}
- {id: 3, label: BODY, length: 0.03224188620376169, volume: 0.034073754582704334,
  height: 0.5954954954954955}
- {id: 4, label: LEG_A, length: 0.23696338893143512, volume: 0.27517791675652364,
  height: 0.22937411095305832}
- {id: 5, label: HEAD_UPARM, length: 0.08216194957673427, volume: 0.13794838616921862,
  height: 0.7291291291291292}
- {id: 6, label: ARM_A, length: 0.2035563617163384, volume: 0.08115879519804473, height: 0.8227259517582101}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
