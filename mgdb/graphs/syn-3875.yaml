id: syn-3875
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1110
nodes:
- {id: 0, label: LEG_B, length: 0.2383432152205635, volume: 0.24858682792165113, height: 0.3167604752970607}
- {id: 1, label: LEG_A, length: 0.2534248134564601, volume: 0.21822006047061918, height: 0.3139462163852408}
- {id: 2, label: BODY, length: 0.08043989412752585, volume: 0.22321545944524782, height: 0.797275641025641}
- {id: 3, label: ARM_B, length: 0.16981651058167105, volume: 0.09714736426975154,
  height: 0.773205128205128}
- {id: 4, label: ARM_A, length: 0.17480424024922844, volume: 0.09123176022084921,
  height: 0.7671351084812622}
- {id: 5, label: HEAD, length: 0.08317132636455093, volume: 0.12159852767188117, height: 0.9370421245421245}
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
