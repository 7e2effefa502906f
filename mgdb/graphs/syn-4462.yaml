id: syn-4462
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.1419543701572773, volume: 0.11041394335511981, height: 0.7294270833333333}
- {id: 1, label: LEG_B, length: 0.25872138587821986, volume: 0.25272331154684097,
  height: 0.28245192307692296}
- {id: 2, label: LOWBODY, length: 0.06415967866966878, volume: 0.1330718954248366,
  height: 0.6494791666666667}
- {id: 3, label: HEAD, length: 0.11653307147830924, volume: 0.15259259259259259, height: 0.8828124999999999}
- {id: 4, label: LEG_A, length: 0.2743488883063728, volume: 0.24871459694989106, height: 0.2749999999999999}
- {id: 5, label: BODY, length: 0.019818810696449623, volume: 0.01664488017429194,
  height: 0.7482638888888887}
- {id: 6, label: ARM_A, length: 0.12446379481370241, volume: 0.08583877995642701,
  height: 0.7404513888888887}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
