id: syn-4273
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.13913457339240057, volume: 0.08685968819599109,
  height: 0.7466746079015288}
- {id: 1, label: HEAD_UPARM, length: 0.08761487110050936, volume: 0.1661207913009302,
  height: 0.8972602739726028}
- {id: 2, label: LOWBODY, length: 0.0613025305288906, volume: 0.1256386741779117,
  height: 0.6651445966514461}
- {id: 3, label: LEG_B, length: 0.2096501325972146, volume: 0.22887462334599765, height: 0.31362653208363367}
- {id: 4, label: BODY, length: 0.018404792769297653, volume: 0.018210402200969474,
  height: 0.7728310502283104}
- {id: 5, label: UNLABELED, length: 0.010747235809072563, volume: 0.007205554827721735,
  height: 0.5753424657534246}
- {id: 6, label: ARM_A, length: 0.07686763529143682, volume: 0.09013494039041006,
  height: 0.7583170254403132}
- {id: 7, label: LEG_A, length: 0.24427747251427476, volume: 0.20463775710729726,
  height: 0.256998213222156}
- {id: 8, label: LOWBODY, length: 0.062319866556096705, volume: 0.058561509236211194,
  height: 0.6260273972602739}
- {id: 9, label: LOWARM_A, length: 0.06166874865222466, volume: 0.01231494825101533,
  height: 0.6164383561643835}
- {id: 10, label: UNLABELED, length: 0.028012140788581885, volume: 0.001441110965544347,
  height: 0.5479452054794521}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 8]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [6, 9]
- [8, 9]
- [9, 10]
