id: syn-2272
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18889274581982088, volume: 0.0853356013891842, height: 0.6606167056986729}
- {id: 1, label: LEG_B, length: 0.23853372484537091, volume: 0.2771989510241689, height: 0.27753810756399194}
- {id: 2, label: BODY, length: 0.028665524785908506, volume: 0.028917712098660425,
  height: 0.7281420765027322}
- {id: 3, label: HEAD_UPARM, length: 0.08486920136914189, volume: 0.13743000921397688,
  height: 0.8845173041894354}
- {id: 4, label: LOWBODY, length: 0.0684192795535227, volume: 0.09554185271812318,
  height: 0.5979052823315117}
- {id: 5, label: ARM_A, length: 0.15612567448222642, volume: 0.11439506697852433,
  height: 0.6621957277694982}
- {id: 6, label: LEG_A, length: 0.2344938491440087, volume: 0.261180806577362, height: 0.26836672738312084}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
