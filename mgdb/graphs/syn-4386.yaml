id: syn-4386
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1470
nodes:
- {id: 0, label: LEG_B, length: 0.24856370252180868, volume: 0.24908722109533468,
  height: 0.2491025304264075}
- {id: 1, label: LEG_A, length: 0.23609188996625505, volume: 0.24408384043272482,
  height: 0.23728219945714024}
- {id: 2, label: BODY, length: 0.01159209814199811, volume: 0.018796484110885733,
  height: 0.7160493827160493}
- {id: 3, label: HEAD, length: 0.0800634385228162, volume: 0.12427315753887762, height: 0.8271604938271606}
- {id: 4, label: ARM_A, length: 0.16981390166657823, volume: 0.07721433400946585,
  height: 0.821983273596177}
- {id: 5, label: LOWBODY, length: 0.07394819658845493, volume: 0.17809330628803247,
  height: 0.6167352537722908}
- {id: 6, label: ARM_B, length: 0.17992677259208884, volume: 0.10845165652467882,
  height: 0.8473251028806584}
edges:
- [0, 1]
- [0, 5]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
