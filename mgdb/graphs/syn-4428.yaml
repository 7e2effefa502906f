id: syn-4428
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2730
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2730
nodes:
- {id: 0, label: UNLABELED, length: 0.055639831706857865, volume: 0.0019587359623922697,
  height: 0.6922222222222222}
- {id: 1, label: ARM_B, length: 0.15240549453988614, volume: 0.08252807521546096,
  height: 0.7798290598290599}
- {id: 2, label: ARM_A, length: 0.10758626761262689, volume: 0.11151736745886655,
  height: 0.6947368421052631}
- {id: 3, label: LOWBODY, length: 0.08674940536122665, volume: 0.2069731000261165,
  height: 0.66}
- {id: 4, label: BODY, length: 0.018585282643701958, volume: 0.013972316531731524,
  height: 0.7933333333333333}
- {id: 5, label: HEAD, length: 0.0758443124917991, volume: 0.12679550796552627, height: 0.9066666666666666}
- {id: 6, label: LEG_A, length: 0.2335424718755739, volume: 0.21219639592582923, height: 0.2495652173913043}
- {id: 7, label: LEG_B, length: 0.2696469337683276, volume: 0.2440585009140768, height: 0.2619444444444445}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
