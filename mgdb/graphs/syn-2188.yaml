id: syn-2188
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.09997873126334406, volume: 0.011844965889496963,
  height: 0.5599999999999999}
- {id: 1, label: ARM_A, length: 0.12036946749220369, volume: 0.11395157058250244,
  height: 0.750175438596491}
- {id: 2, label: BODY, length: 0.08727455917013828, volume: 0.08328960191918436, height: 0.5958974358974359}
- {id: 3, label: LEG_A, length: 0.18313854018815698, volume: 0.09625908988679811,
  height: 0.16999999999999993}
- {id: 4, label: BODY_LEGS, length: 0.09368428968426816, volume: 0.16867831171752004,
  height: 0.4466666666666666}
- {id: 5, label: LEG_B, length: 0.1967455699935893, volume: 0.0939350775920234, height: 0.15268817204301074}
- {id: 6, label: BODY_LEGS, length: 0.10856815311122446, volume: 0.266061923682435,
  height: 0.6599999999999998}
- {id: 7, label: HEAD_UPARM, length: 0.11024068909707511, volume: 0.16597945873003972,
  height: 0.8866666666666666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
