id: syn-4082
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 330
nodes:
- {id: 0, label: BODY_ARM, length: 0.10924824399286125, volume: 0.24951063552133632,
  height: 0.6644736842105263}
- {id: 1, label: LEG_B, length: 0.3058094852411708, volume: 0.24220279263995825, height: 0.2724282296650717}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.11162105839285691, volume: 0.1903954064987603,
  height: 0.8881578947368421}
- {id: 3, label: ARM_A, length: 0.14850556048896726, volume: 0.10126582278481014,
  height: 0.6929824561403509}
- {id: 4, label: LEG_A, length: 0.32481565188414374, volume: 0.21662534255513508,
  height: 0.2530795072788353}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
