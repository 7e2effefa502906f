id: syn-4630
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3525
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3525
nodes:
- {id: 0, label: LEG_B, length: 0.18271401069106297, volume: 0.08711340206185567,
  height: 0.17918552036199095}
- {id: 1, label: LOWARM_A, length: 0.13853300703067825, volume: 0.10044182621502208,
  height: 0.611764705882353}
- {id: 2, label: LEG_A, length: 0.1803433858619168, volume: 0.08122238586156112, height: 0.13933823529411765}
- {id: 3, label: BODY_LEGS, length: 0.21112225858664846, volume: 0.37481590574374074,
  height: 0.5235294117647058}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.11491306411798327, volume: 0.22643593519882177,
  height: 0.8823529411764705}
- {id: 5, label: BODY, length: 0.023501529701679142, volume: 0.011119293078055965,
  height: 0.7470588235294118}
- {id: 6, label: ARM_A, length: 0.14887274401003106, volume: 0.11885125184094254,
  height: 0.6518716577540107}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
