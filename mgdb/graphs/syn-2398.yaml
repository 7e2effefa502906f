id: syn-2398
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.15589139345739897, volume: 0.11147044656987547,
  height: 0.6594634873323398}
- {id: 1, label: LEG_A, length: 0.23765841403492727, volume: 0.2640886258859148, height: 0.27825711820534943}
- {id: 2, label: HEAD_UPARM, length: 0.1198641992776705, volume: 0.17945365719397235,
  height: 0.8434426229508196}
- {id: 3, label: BODY, length: 0.05778815984210918, volume: 0.07176770109406179, height: 0.5836065573770491}
- {id: 4, label: LEG_A, length: 0.08833651345709272, volume: 0.16445331314938413,
  height: 0.43631778058007564}
- {id: 5, label: ARM_A, length: 0.18731244036212988, volume: 0.12082845936833414,
  height: 0.5913782635094109}
- {id: 6, label: LEG_B, length: 0.15314887956867146, volume: 0.08793779673845731,
  height: 0.19672131147540986}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
