id: syn-1751
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2914397706334248, volume: 0.22965607968426988, height: 0.2619549929676512}
- {id: 1, label: BODY_ARM, length: 0.08563593335429523, volume: 0.2029693666604022,
  height: 0.6576652601969057}
- {id: 2, label: LEG_A, length: 0.28099759990844214, volume: 0.25559105431309903,
  height: 0.27461322081575246}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11491745721964804, volume: 0.20823153542567188,
  height: 0.8734177215189872}
- {id: 4, label: ARM_A, length: 0.22700923888418975, volume: 0.10355196391655702,
  height: 0.7641952983725138}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
