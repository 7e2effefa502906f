id: syn-3910
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2070
nodes:
- {id: 0, label: BODY_LEGS, length: 0.19483277308968633, volume: 0.49620418848167536,
  height: 0.5302352266207688}
- {id: 1, label: ARM_B, length: 0.17700213931604084, volume: 0.09869109947643978,
  height: 0.8645616950560865}
- {id: 2, label: HEAD, length: 0.09382276776648826, volume: 0.11518324607329843, height: 0.848644578313253}
- {id: 3, label: ARM_A, length: 0.20272944933132298, volume: 0.1031413612565445, height: 0.8633283132530121}
- {id: 4, label: LEG_B, length: 0.16336116788171756, volume: 0.09633507853403141,
  height: 0.13810079025780547}
- {id: 5, label: LEG_A, length: 0.1682517026147441, volume: 0.09044502617801047, height: 0.13227911646586346}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [4, 5]
