id: syn-3808
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1770
nodes:
- {id: 0, label: ARM_A, length: 0.15281749352822974, volume: 0.09760565223079942,
  height: 0.72}
- {id: 1, label: LEG_A, length: 0.28073582915211387, volume: 0.23590213267041737,
  height: 0.27021387584767864}
- {id: 2, label: LOWBODY, length: 0.07708315205311288, volume: 0.1593615072615465,
  height: 0.6682316118935838}
- {id: 3, label: BODY, length: 0.02806371849820515, volume: 0.03755069998691613, height: 0.7746478873239436}
- {id: 4, label: HEAD, length: 0.08670832335671982, volume: 0.13188538531990057, height: 0.9014084507042256}
- {id: 5, label: LEG_B, length: 0.26714916116716797, volume: 0.23812639016093157,
  height: 0.2891591976099018}
- {id: 6, label: ARM_B, length: 0.10744232224445045, volume: 0.09956823236948843,
  height: 0.6849518161601186}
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
