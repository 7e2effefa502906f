id: syn-2183
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16976427260961757, volume: 0.11217218834937193,
  height: 0.7937950937950938}
- {id: 1, label: LOWBODY, length: 0.09856838123119159, volume: 0.278116506280761,
  height: 0.6432900432900432}
- {id: 2, label: LEG_B, length: 0.2269818596157676, volume: 0.1981929038419158, height: 0.26924295216978145}
- {id: 3, label: BODY, length: 0.01741614743305863, volume: 0.017336369646661277,
  height: 0.7922077922077921}
- {id: 4, label: LEG_A, length: 0.2281343364661811, volume: 0.2042165577021964, height: 0.2535559678416821}
- {id: 5, label: HEAD, length: 0.0856672099096489, volume: 0.1137148314111511, height: 0.9085137085137083}
- {id: 6, label: ARM_A, length: 0.1734677927345346, volume: 0.0762506427679424, height: 0.7413419913419913}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
