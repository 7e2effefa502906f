id: syn-0014
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.18256733304064907, volume: 0.09556103575832306,
  height: 0.7549549549549549}
- {id: 1, label: LEG_B, length: 0.3064177344987153, volume: 0.2459926017262639, height: 0.2596319723979298}
- {id: 2, label: BODY_ARM, length: 0.10496913340476945, volume: 0.25554870530209617,
  height: 0.676205617382088}
- {id: 3, label: HEAD_UPARM, length: 0.09910812939905143, volume: 0.16707768187422933,
  height: 0.8983671171171171}
- {id: 4, label: LEG_A, length: 0.30693766965681474, volume: 0.23581997533908758,
  height: 0.2596319723979298}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
