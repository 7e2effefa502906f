id: syn-4531
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_B, length: 0.17432841174960023, volume: 0.10813242173443684,
  height: 0.8169371196754563}
- {id: 1, label: LEG_B, length: 0.2145753236437064, volume: 0.2329974811083123, height: 0.2867647058823529}
- {id: 2, label: BODY, length: 0.015184934246731502, volume: 0.010165527168046059,
  height: 0.7647058823529412}
- {id: 3, label: HEAD, length: 0.09921188242347195, volume: 0.13359121986326014, height: 0.8961937716262977}
- {id: 4, label: LEG_A, length: 0.23834408801014906, volume: 0.21986326016552715,
  height: 0.24485294117647063}
- {id: 5, label: LOWBODY, length: 0.08792299654612738, volume: 0.20142137459517812,
  height: 0.6397058823529411}
- {id: 6, label: ARM_A, length: 0.17043236338021345, volume: 0.09382871536523928,
  height: 0.7972689075630253}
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
