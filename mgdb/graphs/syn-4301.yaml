id: syn-4301
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 120
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.07971380173220782, volume: 0.17030453535485557,
  height: 0.9208144796380089}
- {id: 1, label: ARM_A, length: 0.09437953202284638, volume: 0.08077375506469742,
  height: 0.7279411764705882}
- {id: 2, label: UNLABELED, length: 0.01577035423435204, volume: 0.005881584106652725,
  height: 0.8235294117647057}
- {id: 3, label: ARM_B, length: 0.21950320786561936, volume: 0.12312116063259704,
  height: 0.7087418300653593}
- {id: 4, label: BODY, length: 0.10702885651946459, volume: 0.2736897137629068, height: 0.6764705882352942}
- {id: 5, label: LEG_A, length: 0.23958347784791487, volume: 0.17749313815187556,
  height: 0.24789915966386547}
- {id: 6, label: LEG_B, length: 0.24402076977759496, volume: 0.16873611292641486,
  height: 0.25394548063127687}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
