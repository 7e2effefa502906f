id: syn-1758
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.2093974482881773, volume: 0.11573151049083834, height: 0.6556390977443609}
- {id: 1, label: BODY_ARM, length: 0.07438055681191007, volume: 0.15503655178961362,
  height: 0.6522556390977443}
- {id: 2, label: HEAD_UPARM, length: 0.10367215788689413, volume: 0.1854172600398747,
  height: 0.8808864265927977}
- {id: 3, label: LEG_B, length: 0.25653928335747456, volume: 0.23241241811449734,
  height: 0.2705949656750572}
- {id: 4, label: LOWARM_A, length: 0.10268912310050055, volume: 0.05696382796923954,
  height: 0.7151702786377708}
- {id: 5, label: LEG_A, length: 0.25332143055504336, volume: 0.2544384315959366, height: 0.29665071770334933}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
