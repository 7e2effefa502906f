id: syn-4243
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.18542181331936955, volume: 0.10307131702238417,
  height: 0.7484779299847794}
- {id: 1, label: BODY, length: 0.10166373020994347, volume: 0.26080166579906294, height: 0.6447368421052633}
- {id: 2, label: HEAD, length: 0.08632778984767137, volume: 0.12116085372201978, height: 0.8966181506849316}
- {id: 3, label: LEG_B, length: 0.23564080767405934, volume: 0.21902654867256635,
  height: 0.25376712328767126}
- {id: 4, label: ARM_A, length: 0.1482105203968383, volume: 0.08003643935450286, height: 0.7180884184308841}
- {id: 5, label: LEG_A, length: 0.2427353385521181, volume: 0.21590317542946383, height: 0.2554794520547945}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
