id: syn-3781
topology: HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 960
nodes:
- {id: 0, label: LOWARM_A, length: 0.07421674240680146, volume: 0.037841984147276915,
  height: 0.5036075036075036}
- {id: 1, label: LEG_B, length: 0.2808713458750168, volume: 0.17246228586039375, height: 0.2727272727272727}
- {id: 2, label: LOWARM_B, length: 0.02464009054985356, volume: 0.02531321912554334,
  height: 0.5487012987012987}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.26679628405560024, volume: 0.5025568908207619,
  height: 0.7792207792207791}
- {id: 4, label: LEG_A, length: 0.35347553711272806, volume: 0.26182562004602405,
  height: 0.2677922077922078}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
