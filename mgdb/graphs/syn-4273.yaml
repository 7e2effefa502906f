id: syn-4273
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.14490632219308378, volume: 0.1137672090112641, height: 0.697094298245614}
- {id: 1, label: LEG_A, length: 0.2201630799095299, volume: 0.10150187734668335, height: 0.1343358395989975}
- {id: 2, label: HEAD_UPARM, length: 0.09474531110360768, volume: 0.15794743429286612,
  height: 0.9009046052631577}
- {id: 3, label: BODY_LEGS, length: 0.21603851842349608, volume: 0.45694618272841053,
  height: 0.5659774436090226}
- {id: 4, label: ARM_A, length: 0.13723649072152197, volume: 0.08911138923654568,
  height: 0.7043650793650795}
- {id: 5, label: LEG_A, length: 0.12568212679300675, volume: 0.0690863579474343, height: 0.19698703279938978}
- {id: 6, label: LEG_B, length: 0.03535595179171374, volume: 0.010387984981226533,
  height: 0.022660818713450298}
- {id: 7, label: UNLABELED, length: 0.02587219906404011, volume: 0.001251564455569462,
  height: 0.5668859649122806}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 7]
- [5, 6]
