id: syn-0475
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3097416508014796, volume: 0.2502459822892752, height: 0.27826775214834903}
- {id: 1, label: BODY_ARM, length: 0.11671437813854309, volume: 0.26904996173608836,
  height: 0.7307579748317239}
- {id: 2, label: ARM_A, length: 0.17067702071134783, volume: 0.0945665245435662, height: 0.7937584803256447}
- {id: 3, label: LEG_A, length: 0.31149225622569926, volume: 0.22936481906636058,
  height: 0.2875159088279534}
- {id: 4, label: HEAD_UPARM, length: 0.09137469412293014, volume: 0.15677271236470974,
  height: 0.9253731343283583}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
