id: syn-0585
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: walk_l
nodes:
- {id: 0, label: BODY_ARM, length: 0.10142708477690784, volume: 0.24675179211469533,
  height: 0.6666666666666666}
- {id: 1, label: HEAD_UPARM, length: 0.10466304653567708, volume: 0.17450716845878136,
  height: 0.888888888888889}
- {id: 2, label: LEG_B, length: 0.28474118520926084, volume: 0.22132616487455195,
  height: 0.2777777777777778}
- {id: 3, label: ARM_A, length: 0.2158381539970001, volume: 0.11267921146953404, height: 0.8447712418300652}
- {id: 4, label: LEG_A, length: 0.29333052948115423, volume: 0.24473566308243727,
  height: 0.26697530864197516}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
