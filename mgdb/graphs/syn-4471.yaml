id: syn-4471
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1995
nodes:
- {id: 0, label: LOWARM_A, length: 0.11131656316560251, volume: 0.08237986270022883,
  height: 0.6214285714285714}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2379181530254179, volume: 0.39922548847033973,
  height: 0.8071428571428572}
- {id: 2, label: LEG_A, length: 0.2961138024694187, volume: 0.2045414539693716, height: 0.2571428571428572}
- {id: 3, label: BODY, length: 0.05734901485713539, volume: 0.08211582467875374, height: 0.5642857142857144}
- {id: 4, label: LEG_B, length: 0.29730246648242553, volume: 0.23173737018130608,
  height: 0.29956709956709954}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
