id: syn-3288
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2769467717940511, volume: 0.26656615693876085, height: 0.25008944543828254}
- {id: 1, label: HEAD_UPARM, length: 0.11462890820631401, volume: 0.17510230454447553,
  height: 0.8538461538461539}
- {id: 2, label: BODY_ARM, length: 0.08341177017224792, volume: 0.17510230454447553,
  height: 0.5923076923076923}
- {id: 3, label: BODY, length: 0.02383617175555338, volume: 0.020748079546270372,
  height: 0.45641025641025634}
- {id: 4, label: ARM_A, length: 0.23769626514336847, volume: 0.16146169861440163,
  height: 0.6539154539154537}
- {id: 5, label: LEG_A, length: 0.2634801129284652, volume: 0.20101945581161604, height: 0.22294871794871793}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
