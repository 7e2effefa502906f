id: syn-3804
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1650
nodes:
- {id: 0, label: ARM_A, length: 0.16022715090728598, volume: 0.11330304996755354,
  height: 0.7155263157894738}
- {id: 1, label: LEG_A, length: 0.26884095675473674, volume: 0.23465282284231018,
  height: 0.25402792696025783}
- {id: 2, label: BODY, length: 0.08147544011582487, volume: 0.16067488643737832, height: 0.6583333333333334}
- {id: 3, label: HEAD_UPARM, length: 0.10911932193613448, volume: 0.16417910447761194,
  height: 0.8812326869806092}
- {id: 4, label: LEG_B, length: 0.2635470428735853, volume: 0.23088903309539258, height: 0.2604166666666667}
- {id: 5, label: ARM_B, length: 0.11679008741243257, volume: 0.0963011031797534, height: 0.6838642659279779}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
