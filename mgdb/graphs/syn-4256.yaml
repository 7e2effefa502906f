id: syn-4256
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.19191213540171145, volume: 0.09728908031416265,
  height: 0.6879222972972973}
- {id: 1, label: BODY_LEGS, length: 0.16148032043041663, volume: 0.3989105649860653,
  height: 0.6348014681348016}
- {id: 2, label: UNLABELED, length: 0.019794712875014938, volume: 0.008614137319483151,
  height: 0.8273273273273274}
- {id: 3, label: HEAD, length: 0.07198237029195997, volume: 0.11122371421332658, height: 0.9253003003003002}
- {id: 4, label: ARM_A, length: 0.1573226197261865, volume: 0.09374208259437547, height: 0.7371171171171171}
- {id: 5, label: LEG_B, length: 0.20095144269524415, volume: 0.14745376235115276,
  height: 0.22908622908622908}
- {id: 6, label: LEG_A, length: 0.19655639857946616, volume: 0.142766658221434, height: 0.24905550712002325}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
