id: syn-4258
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.12886371839547134, volume: 0.11099809281627465,
  height: 0.7230263157894739}
- {id: 1, label: LEG_B, length: 0.2503769981124553, volume: 0.2291163382072473, height: 0.26442495126705645}
- {id: 2, label: LOWBODY, length: 0.08019473838761758, volume: 0.1689764780673872,
  height: 0.6506892230576441}
- {id: 3, label: BODY, length: 0.02286137870242583, volume: 0.016020343293070567,
  height: 0.7499999999999999}
- {id: 4, label: LEG_A, length: 0.2667880503334179, volume: 0.23496503496503499, height: 0.26471734892787513}
- {id: 5, label: HEAD_UPARM, length: 0.10911582951969513, volume: 0.1771137952956135,
  height: 0.8782894736842105}
- {id: 6, label: ARM_A, length: 0.14179928654891708, volume: 0.0628099173553719, height: 0.6250000000000001}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
