id: syn-4712
topology: BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 105
nodes:
- {id: 0, label: LOWARM_B, length: 0.15947392205864055, volume: 0.0842362057831671,
  height: 0.6707979995651228}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.1378391518283164, volume: 0.2919566621224079,
  height: 0.8959918822932521}
- {id: 2, label: BODY, length: 0.07082606991270354, volume: 0.09722321877018009, height: 0.7128361237950279}
- {id: 3, label: LEG_B, length: 0.18340554215306218, volume: 0.07454975963263255,
  height: 0.14742335290280492}
- {id: 4, label: BODY_LEGS, length: 0.14993566906434197, volume: 0.2736600416158427,
  height: 0.49961948249619487}
- {id: 5, label: LEG_A, length: 0.19259682095838576, volume: 0.07749156920427637,
  height: 0.14375688867894817}
- {id: 6, label: LOWARM_A, length: 0.10592282402454965, volume: 0.10088254287149312,
  height: 0.6771037181996087}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
