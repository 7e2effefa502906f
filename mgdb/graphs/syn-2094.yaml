id: syn-2094
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18984977863338398, volume: 0.10198135198135198,
  height: 0.8203842940685044}
- {id: 1, label: LEG_B, length: 0.20345192528965464, volume: 0.2805215617715618, height: 0.29350403034613565}
- {id: 2, label: BODY, length: 0.06328728712311812, volume: 0.060387529137529136,
  height: 0.658869395711501}
- {id: 3, label: LOWBODY, length: 0.04814122889264867, volume: 0.057109557109557105,
  height: 0.599740090968161}
- {id: 4, label: HEAD, length: 0.0926355621808171, volume: 0.1346153846153846, height: 0.8582731338149294}
- {id: 5, label: LEG_A, length: 0.21008315085163154, volume: 0.2668997668997669, height: 0.29350403034613565}
- {id: 6, label: ARM_A, length: 0.19255106702874603, volume: 0.09848484848484848,
  height: 0.817878028404344}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
