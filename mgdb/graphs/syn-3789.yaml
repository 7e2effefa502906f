id: syn-3789
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1200
nodes:
- {id: 0, label: ARM_A, length: 0.1219462291475505, volume: 0.10476795931341387, height: 0.6764264264264266}
- {id: 1, label: BODY, length: 0.03553795118760818, volume: 0.03636363636363637, height: 0.7500000000000001}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.09923587908571406, volume: 0.18512396694214878,
  height: 0.891891891891892}
- {id: 3, label: LEG_A, length: 0.28001038847066584, volume: 0.23496503496503499,
  height: 0.24903474903474898}
- {id: 4, label: LOWBODY, length: 0.0652468123671647, volume: 0.12854418308963764,
  height: 0.641891891891892}
- {id: 5, label: LEG_B, length: 0.261596811796481, volume: 0.23038779402415768, height: 0.27267267267267253}
- {id: 6, label: ARM_B, length: 0.13642592794481576, volume: 0.07984742530197077,
  height: 0.6287001287001288}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
