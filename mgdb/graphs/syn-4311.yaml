id: syn-4311
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_A, length: 0.1473804278103176, volume: 0.08585994097129059, height: 0.7583965330444203}
- {id: 1, label: LEG_A, length: 0.24424791399412105, volume: 0.17158572578481351,
  height: 0.22947440742013053}
- {id: 2, label: LOWBODY, length: 0.11976539483183739, volume: 0.30601019586799033,
  height: 0.6478873239436622}
- {id: 3, label: BODY, length: 0.03177015485579873, volume: 0.03971022269922189, height: 0.823943661971831}
- {id: 4, label: HEAD, length: 0.06553034803815666, volume: 0.10745908237188087, height: 0.9295774647887325}
- {id: 5, label: LEG_B, length: 0.21904066087676405, volume: 0.17467131741346928,
  height: 0.2531504818383988}
- {id: 6, label: ARM_B, length: 0.1722650995930046, volume: 0.11470351489133351, height: 0.715059588299025}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
