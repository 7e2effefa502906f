id: syn-4061
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2100
nodes:
- {id: 0, label: ARM_B, length: 0.1661268884167509, volume: 0.0824981667074065, height: 0.7723214285714286}
- {id: 1, label: LEG_B, length: 0.20307239770694593, volume: 0.14495233439256905,
  height: 0.1607142857142857}
- {id: 2, label: BODY, length: 0.014701662730442502, volume: 0.020410657540943532,
  height: 0.6408730158730159}
- {id: 3, label: HEAD, length: 0.07855341326212129, volume: 0.10168662918601809, height: 0.7857142857142858}
- {id: 4, label: LEG_A, length: 0.2197148633556802, volume: 0.1745294549010022, height: 0.19540816326530613}
- {id: 5, label: BODY_LEGS, length: 0.13479451755834557, volume: 0.3802248838914691,
  height: 0.3994963369963371}
- {id: 6, label: ARM_A, length: 0.18303625696971348, volume: 0.09569787338059155,
  height: 0.791108630952381}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
