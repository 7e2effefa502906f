id: syn-1182
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.07563694516970668, volume: 0.09779765420639608,
  height: 0.5420875420875421}
- {id: 1, label: LEG_B, length: 0.2616161111158026, volume: 0.24850223609821956, height: 0.2666323731138546}
- {id: 2, label: BODY, length: 0.029506260983065656, volume: 0.03366804489072652,
  height: 0.6320987654320989}
- {id: 3, label: HEAD_UPARM, length: 0.12538788679664883, volume: 0.1947514977639018,
  height: 0.842249657064472}
- {id: 4, label: LOWBODY, length: 0.028710201707448937, volume: 0.032486709982279975,
  height: 0.5617283950617284}
- {id: 5, label: LEG_A, length: 0.27145251777916773, volume: 0.2869800016876213, height: 0.2614280947614282}
- {id: 6, label: ARM_A, length: 0.20769007644815973, volume: 0.10581385537085478,
  height: 0.8031077054065562}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
