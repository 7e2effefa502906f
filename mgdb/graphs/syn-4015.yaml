id: syn-4015
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 720
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2614985180430154, volume: 0.19957826841974693,
  height: 0.17094017094017094}
- {id: 1, label: BODY_LEGS, length: 0.20608422624727787, volume: 0.48362689159017613,
  height: 0.6119711042311662}
- {id: 2, label: BODY, length: 0.017373334573473107, volume: 0.015256760109154055,
  height: 0.8421052631578949}
- {id: 3, label: ARM_A, length: 0.18677383058628522, volume: 0.10183577276110146,
  height: 0.7218973359324237}
- {id: 4, label: ARM_B, length: 0.18247508243936655, volume: 0.08930786405358472,
  height: 0.7264457439896036}
- {id: 5, label: UNLABELED, length: 0.02079455112237174, volume: 0.009550979905730589,
  height: 0.8728070175438599}
- {id: 6, label: LOWBODY, length: 0.0587122357767367, volume: 0.012651947407591168,
  height: 0.7982456140350879}
- {id: 7, label: HEAD, length: 0.0662882212114734, volume: 0.08819151575291491, height: 0.9314194577352473}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
