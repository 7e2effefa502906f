id: syn-4072
topology: BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2610
nodes:
- {id: 0, label: LOWARM_A, length: 0.11163746798474193, volume: 0.0731523378582202,
  height: 0.6059467918622847}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.15183176133343193, volume: 0.340623428858723,
  height: 0.8587078023697743}
- {id: 2, label: BODY, length: 0.07272869772853026, volume: 0.09150326797385622, height: 0.6468440271257173}
- {id: 3, label: LEG_A, length: 0.306557051114176, volume: 0.22938662644544996, height: 0.29544710121192264}
- {id: 4, label: LEG_B, length: 0.26261673761987697, volume: 0.18426344896933133,
  height: 0.26989846053062555}
- {id: 5, label: LOWARM_B, length: 0.09462828421924281, volume: 0.0810708898944193,
  height: 0.5905432595573441}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
