id: syn-4300
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 30
nodes:
- {id: 0, label: LEG_A, length: 0.29057915424766223, volume: 0.2414889389323089, height: 0.27426545086119536}
- {id: 1, label: ARM_A, length: 0.1419063220407642, volume: 0.11710160286130612, height: 0.6785714285714287}
- {id: 2, label: LOWBODY, length: 0.05123484104771355, volume: 0.08597165187442043,
  height: 0.6560846560846559}
- {id: 3, label: BODY, length: 0.04526558583794957, volume: 0.06199496622069148, height: 0.7571428571428572}
- {id: 4, label: HEAD_UPARM, length: 0.09259173594413847, volume: 0.17472512915617963,
  height: 0.9000000000000002}
- {id: 5, label: LEG_B, length: 0.2478916434668295, volume: 0.232613591204133, height: 0.3191697191697192}
- {id: 6, label: ARM_B, length: 0.1305307174149426, volume: 0.08610411975096038, height: 0.6323308270676692}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
