id: syn-0499
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18317145344273114, volume: 0.1086400533748471, height: 0.8344155844155844}
- {id: 1, label: BODY, length: 0.01557644666766968, volume: 0.010452574224396752,
  height: 0.8181818181818181}
- {id: 2, label: HEAD, length: 0.08306316116968201, volume: 0.11575669965528744, height: 0.923076923076923}
- {id: 3, label: BODY_LEGS, length: 0.1970526716484315, volume: 0.5035027243411542,
  height: 0.5606060606060607}
- {id: 4, label: ARM_A, length: 0.1649418945029827, volume: 0.0944067608139664, height: 0.7108585858585859}
- {id: 5, label: LEG_B, length: 0.16264423187627028, volume: 0.07383520515956854,
  height: 0.14363636363636362}
- {id: 6, label: LEG_A, length: 0.16239724735689343, volume: 0.09073724007561434,
  height: 0.13752913752913754}
- {id: 7, label: UNLABELED, length: 0.03115289333533936, volume: 0.002668742355165128,
  height: 0.5333333333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
