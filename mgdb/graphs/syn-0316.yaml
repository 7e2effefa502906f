id: syn-0316
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.24503786372772593, volume: 0.20329350043719033,
  height: 0.24232804232804228}
- {id: 1, label: LOWARM_A, length: 0.08485466804586968, volume: 0.07126202273389683,
  height: 0.5138888888888887}
- {id: 2, label: HEAD_UPARM, length: 0.1045423699737677, volume: 0.18726318857475954,
  height: 0.8514887436456063}
- {id: 3, label: UNLABELED, length: 0.01801453955280775, volume: 0.008452346254736228,
  height: 0.4999999999999999}
- {id: 4, label: LEG_A, length: 0.27674115205352867, volume: 0.3044301952783445, height: 0.2750677506775068}
- {id: 5, label: BODY_ARM, length: 0.06451769811787895, volume: 0.11949868842902943,
  height: 0.6030864197530864}
- {id: 6, label: ARM_A, length: 0.20629170852842124, volume: 0.10580005829204313,
  height: 0.8056551174830747}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [5, 6]
