id: syn-3012
topology: ARM_C+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 1
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.13891132242528728, volume: 0.10714015867019265,
  height: 0.7680722891566265}
- {id: 1, label: HEAD_UPARM, length: 0.12846605972895292, volume: 0.2355119002644503,
  height: 0.8852409638554216}
- {id: 2, label: BODY_ARM, length: 0.09013638526739924, volume: 0.17295051001133355,
  height: 0.663004961020553}
- {id: 3, label: LEG_B, length: 0.3157869194747396, volume: 0.24760105780128444, height: 0.26687883609911345}
- {id: 4, label: LEG_A, length: 0.326699313103621, volume: 0.23679637325273892, height: 0.2620481927710843}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
