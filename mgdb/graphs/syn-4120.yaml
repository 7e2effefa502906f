id: syn-4120
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 30
nodes:
- {id: 0, label: UNLABELED, length: 0.027004273312782514, volume: 0.0007506568247216314,
  height: 0.5092592592592592}
- {id: 1, label: ARM_B, length: 0.16560142052838314, volume: 0.09683473038909045,
  height: 0.693019943019943}
- {id: 2, label: LEG_B, length: 0.14399669670837545, volume: 0.06293006380583009,
  height: 0.1711111111111111}
- {id: 3, label: LEG_A, length: 0.05444111309691497, volume: 0.06668334792943825,
  height: 0.38940329218107}
- {id: 4, label: LEG_A, length: 0.04453074377137796, volume: 0.010759414487676717,
  height: 0.3229166666666667}
- {id: 5, label: BODY_LEGS, length: 0.1400007384520967, volume: 0.39472038033279117,
  height: 0.6113123993558776}
- {id: 6, label: HEAD, length: 0.08961972999757728, volume: 0.13311647691730263, height: 0.8949652777777777}
- {id: 7, label: LEG_B, length: 0.051415097176158664, volume: 0.07794320030026272,
  height: 0.3894032921810699}
- {id: 8, label: LEG_A, length: 0.1521559395558319, volume: 0.06956086575753784, height: 0.15483539094650206}
- {id: 9, label: ARM_A, length: 0.1312342474005014, volume: 0.08670086325534843, height: 0.6710858585858585}
edges:
- [0, 1]
- [1, 5]
- [1, 6]
- [1, 9]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 9]
- [7, 8]
