id: syn-3886
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1350
nodes:
- {id: 0, label: BODY_LEGS, length: 0.11070170795231102, volume: 0.31084337349397595,
  height: 0.7619474313022699}
- {id: 1, label: LEG_B, length: 0.19965253409576525, volume: 0.16465863453815263,
  height: 0.3065894678797904}
- {id: 2, label: LEG_A, length: 0.21186361832321718, volume: 0.1741633199464525, height: 0.3283929090380702}
- {id: 3, label: BODY, length: 0.025729872983538113, volume: 0.04176706827309237,
  height: 0.8978494623655914}
- {id: 4, label: ARM_A, length: 0.19176045021533203, volume: 0.10562248995983937,
  height: 0.788241415192508}
- {id: 5, label: ARM_B, length: 0.1807854449349143, volume: 0.08366800535475236, height: 0.8503584229390678}
- {id: 6, label: HEAD, length: 0.07950637149492196, volume: 0.11927710843373496, height: 0.9800307219662059}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
