id: syn-3911
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2100
nodes:
- {id: 0, label: BODY_LEGS, length: 0.18439196704268432, volume: 0.501949186718645,
  height: 0.5117647058823529}
- {id: 1, label: UNLABELED, length: 0.012587027050394408, volume: 0.006183626831563382,
  height: 0.7294117647058823}
- {id: 2, label: HEAD, length: 0.08313585684602083, volume: 0.10606264282833712, height: 0.8235294117647058}
- {id: 3, label: ARM_A, length: 0.20023351241681614, volume: 0.09208226912219383,
  height: 0.84349376114082}
- {id: 4, label: ARM_B, length: 0.18559627650468954, volume: 0.10068557601828201,
  height: 0.8352941176470586}
- {id: 5, label: LEG_B, length: 0.1678930300075545, volume: 0.09974458932652237, height: 0.1376470588235294}
- {id: 6, label: LEG_A, length: 0.16616233013184017, volume: 0.09329210915445622,
  height: 0.12904411764705886}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [5, 6]
