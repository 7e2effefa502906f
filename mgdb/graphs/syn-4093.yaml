id: syn-4093
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 60
nodes:
- {id: 0, label: LOWARM_A, length: 0.10461599269698191, volume: 0.09247706422018351,
  height: 0.5458874458874459}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.10978753984360062, volume: 0.20183486238532114,
  height: 0.8896103896103896}
- {id: 2, label: BODY_ARM, length: 0.08340788002870181, volume: 0.1541284403669725,
  height: 0.6934137291280148}
- {id: 3, label: LEG_B, length: 0.18518945696625827, volume: 0.09308868501529054,
  height: 0.14300144300144302}
- {id: 4, label: ARM_A, length: 0.13363487768286014, volume: 0.11498470948012235,
  height: 0.7255787690570298}
- {id: 5, label: BODY_LEGS, length: 0.11598145396581575, volume: 0.21137614678899086,
  height: 0.45511506037821814}
- {id: 6, label: LEG_A, length: 0.19687930689176739, volume: 0.08048929663608563,
  height: 0.16450216450216448}
- {id: 7, label: BODY, length: 0.04068674575684374, volume: 0.04513761467889909, height: 0.5964749536178108}
- {id: 8, label: UNLABELED, length: 0.029816746167170317, volume: 0.006483180428134557,
  height: 0.5714285714285715}
edges:
- [0, 2]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [7, 8]
