id: syn-2940
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.12387774099126615, volume: 0.08967651610050845,
  height: 0.7168674698795181}
- {id: 1, label: LEG_B, length: 0.27816821717111506, volume: 0.24360769287451184,
  height: 0.2673334848829279}
- {id: 2, label: BODY, length: 0.07397744306876261, volume: 0.11016137351705844, height: 0.6514056224899598}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11526645219902228, volume: 0.23292314494141922,
  height: 0.884446878422782}
- {id: 4, label: LEG_A, length: 0.27816821717111506, volume: 0.2345442487657505, height: 0.26710616049102065}
- {id: 5, label: ARM_A, length: 0.1305419293987188, volume: 0.0890870238007516, height: 0.7152245345016428}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
