id: syn-3751
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.10864427444048573, volume: 0.08431550317316411,
  height: 0.6162162162162163}
- {id: 1, label: LEG_B, length: 0.2783201137045215, volume: 0.21966066571687606, height: 0.2652761457109282}
- {id: 2, label: BODY, length: 0.07727519784680775, volume: 0.13936018650433882, height: 0.6891891891891893}
- {id: 3, label: LOWBODY, length: 0.02075313771181486, volume: 0.02279497474420412,
  height: 0.5878378378378377}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.1131501305042846, volume: 0.1957000388550706,
  height: 0.8851351351351352}
- {id: 5, label: LEG_A, length: 0.285275595436398, volume: 0.24180805595130167, height: 0.2662162162162162}
- {id: 6, label: ARM_A, length: 0.11658155035568746, volume: 0.0963605750550447, height: 0.7702702702702701}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
