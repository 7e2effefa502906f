id: syn-1657
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.20065007991239886, volume: 0.0900695931477516, height: 0.8744588744588745}
- {id: 1, label: LEG_B, length: 0.22217483893466097, volume: 0.22724839400428265,
  height: 0.26557938185845154}
- {id: 2, label: BODY, length: 0.09035721687089432, volume: 0.23112955032119914, height: 0.656084656084656}
- {id: 3, label: HEAD_UPARM, length: 0.2454454765288154, volume: 0.20998394004282656,
  height: 0.8949745906267644}
- {id: 4, label: LEG_A, length: 0.24137238775323047, volume: 0.24156852248394006,
  height: 0.2507138251819102}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
