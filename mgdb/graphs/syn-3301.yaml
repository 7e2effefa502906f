id: syn-3301
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16508603719762402, volume: 0.11155566015533065,
  height: 0.6709237973605789}
- {id: 1, label: LEG_B, length: 0.23120389998472604, volume: 0.22016945163567897,
  height: 0.2725194330132602}
- {id: 2, label: BODY, length: 0.07876726315239352, volume: 0.17821840433043068, height: 0.6538368433793269}
- {id: 3, label: UNLABELED, length: 0.013034590821903048, volume: 0.003353730289479877,
  height: 0.7654320987654322}
- {id: 4, label: HEAD, length: 0.09476497377790888, volume: 0.1332666509767004, height: 0.888888888888889}
- {id: 5, label: LEG_A, length: 0.2547784651756657, volume: 0.2451753353730289, height: 0.2503832808843701}
- {id: 6, label: ARM_A, length: 0.16236476988977877, volume: 0.10826076723935042,
  height: 0.6946502057613168}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
