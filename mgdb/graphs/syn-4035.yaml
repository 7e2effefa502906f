id: syn-4035
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1320
nodes:
- {id: 0, label: LEG_B, length: 0.21724464762964177, volume: 0.2046586945690085, height: 0.28208616780045354}
- {id: 1, label: LOWBODY, length: 0.10616637231969887, volume: 0.26569506726457404,
  height: 0.5007936507936508}
- {id: 2, label: LEG_A, length: 0.23234578431467368, volume: 0.20615346287992029,
  height: 0.22789115646258498}
- {id: 3, label: ARM_B, length: 0.1766915519561089, volume: 0.08931240657698057, height: 0.8259259259259258}
- {id: 4, label: HEAD, length: 0.06516270181732782, volume: 0.10264075734927755, height: 0.794973544973545}
- {id: 5, label: BODY, length: 0.02941131642321316, volume: 0.030767314399601398,
  height: 0.6904761904761905}
- {id: 6, label: ARM_A, length: 0.17297762553933568, volume: 0.10077229696063777,
  height: 0.6253968253968253}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
