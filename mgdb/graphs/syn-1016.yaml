id: syn-1016
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.21941951722632022, volume: 0.10596203546920951,
  height: 0.712106135986733}
- {id: 1, label: HEAD_UPARM, length: 0.08479316501012772, volume: 0.15408608858390518,
  height: 0.8948590381426202}
- {id: 2, label: LEG_B, length: 0.30166216653061234, volume: 0.26120666607254256,
  height: 0.2672005824535857}
- {id: 3, label: BODY_ARM, length: 0.1127953753220045, volume: 0.25648337937795207,
  height: 0.6570090722856307}
- {id: 4, label: LEG_A, length: 0.28132977591093516, volume: 0.2222618304963907, height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
