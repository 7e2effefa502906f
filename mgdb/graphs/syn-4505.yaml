id: syn-4505
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 735
nodes:
- {id: 0, label: LEG_B, length: 0.21825381384963397, volume: 0.16387904754057842,
  height: 0.23773584905660375}
- {id: 1, label: BODY_LEGS, length: 0.11203033045692817, volume: 0.2563236384609047,
  height: 0.6426886792452831}
- {id: 2, label: LEG_A, length: 0.2118025192791872, volume: 0.15094339622641512, height: 0.25374105400130126}
- {id: 3, label: ARM_B, length: 0.14314531480884018, volume: 0.10941748372744502,
  height: 0.6392896781354053}
- {id: 4, label: ARM_A, length: 0.16294166990453524, volume: 0.10859355689214799,
  height: 0.6666666666666666}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.15182635170087513, volume: 0.2108428771525089,
  height: 0.8888888888888891}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
