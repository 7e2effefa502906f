id: syn-3791
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1260
nodes:
- {id: 0, label: LEG_A, length: 0.2625481909207025, volume: 0.2641294727525604, height: 0.2796052631578947}
- {id: 1, label: ARM_A, length: 0.1365429215088356, volume: 0.11569098495385004, height: 0.7711466165413535}
- {id: 2, label: BODY, length: 0.07580747641501864, volume: 0.15994436717663424, height: 0.6848214285714287}
- {id: 3, label: LEG_B, length: 0.2482282929520847, volume: 0.219243899355165, height: 0.29613095238095244}
- {id: 4, label: HEAD, length: 0.11185334264651701, volume: 0.13984068782399797, height: 0.8815476190476192}
- {id: 5, label: ARM_B, length: 0.16501977555684164, volume: 0.1011505879377924, height: 0.7406655844155843}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
