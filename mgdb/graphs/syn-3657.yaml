id: syn-3657
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11564179207195896, volume: 0.10264116049240016,
  height: 0.6304824561403509}
- {id: 1, label: LOWBODY, length: 0.06674305798499644, volume: 0.10223660636883779,
  height: 0.578926282051282}
- {id: 2, label: LEG_B, length: 0.23751014265352868, volume: 0.26567647228804253,
  height: 0.2473323170731707}
- {id: 3, label: BODY, length: 0.029512450541648264, volume: 0.03924174998555164,
  height: 0.7177083333333332}
- {id: 4, label: LEG_A, length: 0.25068806214395845, volume: 0.26376928856267695,
  height: 0.24888392857142852}
- {id: 5, label: HEAD_UPARM, length: 0.09133515501422462, volume: 0.1452349303588973,
  height: 0.8749999999999999}
- {id: 6, label: ARM_A, length: 0.20856933958968452, volume: 0.0811997919435936, height: 0.8458614864864862}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
