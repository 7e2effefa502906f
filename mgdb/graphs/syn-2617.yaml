id: syn-2617
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.1064769796229402, volume: 0.09052363790544839, height: 0.8027403732577368}
- {id: 1, label: BODY, length: 0.03434457916846565, volume: 0.038477846088615646,
  height: 0.7423025435073629}
- {id: 2, label: LEG_B, length: 0.2951100411790639, volume: 0.2379690481238075, height: 0.2732468334877973}
- {id: 3, label: LOWBODY, length: 0.060918681838740975, volume: 0.10483358066567733,
  height: 0.6498722161372763}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.11450896907853524, volume: 0.21878312486750054,
  height: 0.8913548932572396}
- {id: 5, label: LOWARM_A, length: 0.0991509590323007, volume: 0.052045791816832734,
  height: 0.7250177179305458}
- {id: 6, label: LEG_A, length: 0.2894897900799534, volume: 0.2573669705321179, height: 0.32015016588091494}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
