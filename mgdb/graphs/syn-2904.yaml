id: syn-2904
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2345383858218915, volume: 0.2539854679535842, height: 0.28579527048914805}
- {id: 1, label: ARM_A, length: 0.19899825728466303, volume: 0.09814553736037306,
  height: 0.8770833333333334}
- {id: 2, label: BODY, length: 0.07126436987667291, volume: 0.17677041535625204, height: 0.6728670634920635}
- {id: 3, label: LEG_A, length: 0.24067704586293281, volume: 0.25984166576293244,
  height: 0.271596459096459}
- {id: 4, label: HEAD_UPARM, length: 0.2545219411538398, volume: 0.21125691356685825,
  height: 0.900326797385621}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
