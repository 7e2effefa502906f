id: syn-4384
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1410
nodes:
- {id: 0, label: LEG_A, length: 0.24255343380877437, volume: 0.23793284365162642,
  height: 0.2625955604679007}
- {id: 1, label: LEG_B, length: 0.2500678156996537, volume: 0.24383525708289613, height: 0.2736483374781246}
- {id: 2, label: BODY, length: 0.0828317543443222, volume: 0.19425498426023086, height: 0.6691017316017315}
- {id: 3, label: ARM_A, length: 0.17397440890084045, volume: 0.10086568730325289,
  height: 0.6658008658008657}
- {id: 4, label: ARM_B, length: 0.1651340538331492, volume: 0.10243966421825813, height: 0.6748608534322821}
- {id: 5, label: HEAD, length: 0.08543853341325999, volume: 0.12067156348373556, height: 0.8953399541634834}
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
