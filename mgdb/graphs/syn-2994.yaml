id: syn-2994
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2298009413932927, volume: 0.20648860502249963, height: 0.26283914728682173}
- {id: 1, label: ARM_B, length: 0.20221587115588838, volume: 0.10378864857018436,
  height: 0.7206159648020113}
- {id: 2, label: BODY, length: 0.10456409998777973, volume: 0.2743504137030048, height: 0.6569767441860465}
- {id: 3, label: LEG_A, length: 0.2221818172256346, volume: 0.1962548991145304, height: 0.2621124031007752}
- {id: 4, label: UNLABELED, length: 0.013849282260017406, volume: 0.006024096385542169,
  height: 0.7919896640826873}
- {id: 5, label: HEAD, length: 0.09182614212222594, volume: 0.12701408041805778, height: 0.9163606691146472}
- {id: 6, label: ARM_A, length: 0.09898396114626651, volume: 0.08455508782116418,
  height: 0.7674418604651162}
- {id: 7, label: UNLABELED, length: 0.017480485855187234, volume: 0.0007983742197706489,
  height: 0.7751937984496124}
- {id: 8, label: UNLABELED, length: 0.019097398853707467, volume: 0.0007257947452460445,
  height: 0.749031007751938}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
