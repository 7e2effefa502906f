id: syn-4688
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 285
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.0914873585397988, volume: 0.1845107503290917,
  height: 0.917572463768116}
- {id: 1, label: BODY, length: 0.014852246149864573, volume: 0.01682024279654819,
  height: 0.8115942028985507}
- {id: 2, label: ARM_A, length: 0.23391726292882126, volume: 0.13960801521135, height: 0.6811594202898551}
- {id: 3, label: LOWARM_A, length: 0.09986298962025099, volume: 0.07203451806347813,
  height: 0.7263427109974424}
- {id: 4, label: LOWBODY, length: 0.09168973926646358, volume: 0.20798595875383938,
  height: 0.6950080515297907}
- {id: 5, label: LEG_A, length: 0.24756335050889985, volume: 0.1888255082638584, height: 0.27053140096618356}
- {id: 6, label: LEG_B, length: 0.22062705298590096, volume: 0.19021500658183413,
  height: 0.3189711450581016}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
