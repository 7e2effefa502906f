id: syn-4421
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2250
nodes:
- {id: 0, label: LEG_A, length: 0.183682006862168, volume: 0.16088126040732678, height: 0.2284972411554689}
- {id: 1, label: BODY_LEGS, length: 0.1171099352713663, volume: 0.33879851415396445,
  height: 0.6202531645569619}
- {id: 2, label: ARM_A, length: 0.15110429906418615, volume: 0.06788779300627643,
  height: 0.896988214753383}
- {id: 3, label: LEG_B, length: 0.18715418016483676, volume: 0.1597284488279749, height: 0.2408484433800889}
- {id: 4, label: LOWBODY, length: 0.01826636239088252, volume: 0.02433713334187268,
  height: 0.7974683544303797}
- {id: 5, label: UNLABELED, length: 0.010918114990265508, volume: 0.005507877545792238,
  height: 0.8354430379746836}
- {id: 6, label: BODY, length: 0.05366707240807215, volume: 0.022415780709619575,
  height: 0.8911392405063292}
- {id: 7, label: LOWBODY, length: 0.05696260853792626, volume: 0.034584347380555915,
  height: 0.7647679324894514}
- {id: 8, label: ARM_B, length: 0.16502768120025862, volume: 0.10055078775457924,
  height: 0.8366297468354429}
- {id: 9, label: HEAD, length: 0.05610773911003755, volume: 0.08530805687203792, height: 0.9177215189873417}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 7]
- [1, 8]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 9]
- [6, 9]
- [7, 8]
