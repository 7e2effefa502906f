id: syn-0015
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09517458245580375, volume: 0.16980842911877395,
  height: 0.8983671171171171}
- {id: 1, label: LEG_B, length: 0.29425618377424123, volume: 0.24659003831417622,
  height: 0.2596319723979298}
- {id: 2, label: BODY_ARM, length: 0.10080296644809958, volume: 0.25256704980842914,
  height: 0.676205617382088}
- {id: 3, label: LEG_A, length: 0.2947554829929456, volume: 0.23279693486590036, height: 0.2596319723979298}
- {id: 4, label: ARM_A, length: 0.21501078432890974, volume: 0.0982375478927203, height: 0.834525702172761}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
