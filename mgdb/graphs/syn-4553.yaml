id: syn-4553
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_B, length: 0.31443522732614276, volume: 0.2057755337053769, height: 0.23065015479876158}
- {id: 1, label: LEG_A, length: 0.2590152218780508, volume: 0.1673310302063956, height: 0.2946247464503043}
- {id: 2, label: BODY_LEGS, length: 0.17085353220404154, volume: 0.3264239525201524,
  height: 0.6470588235294119}
- {id: 3, label: ARM_A, length: 0.12834399533815302, volume: 0.09221365931437683,
  height: 0.698529411764706}
- {id: 4, label: HEAD_UPARM, length: 0.12735202325361178, volume: 0.20825582425369826,
  height: 0.8970588235294118}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
