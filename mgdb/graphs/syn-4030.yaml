id: syn-4030
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1350
nodes:
- {id: 0, label: BODY, length: 0.03503056808403031, volume: 0.027171833141982397,
  height: 0.7506493506493507}
- {id: 1, label: ARM_B, length: 0.134333455090488, volume: 0.07003444316877154, height: 0.8437710437710438}
- {id: 2, label: LEG_B, length: 0.19195270510524998, volume: 0.17489475698430926,
  height: 0.3852272727272726}
- {id: 3, label: BODY_LEGS, length: 0.12190888405380114, volume: 0.2754177828804695,
  height: 0.4387445887445888}
- {id: 4, label: LOWBODY, length: 0.05849793753433673, volume: 0.05140961857379769,
  height: 0.5935606060606059}
- {id: 5, label: LOWBODY, length: 0.019627335463558222, volume: 0.015052940426074756,
  height: 0.7363636363636363}
- {id: 6, label: HEAD, length: 0.0747748237847646, volume: 0.11544839903048859, height: 0.8593939393939394}
- {id: 7, label: LOWBODY, length: 0.03465883407303738, volume: 0.0780711825487945,
  height: 0.6512987012987013}
- {id: 8, label: ARM_A, length: 0.1891920774337274, volume: 0.11481056257175662, height: 0.644155844155844}
- {id: 9, label: LEG_A, length: 0.14002337937700632, volume: 0.0776884806735553, height: 0.19285714285714284}
edges:
- [0, 1]
- [0, 5]
- [0, 6]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 7]
- [3, 8]
- [3, 9]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
- [8, 9]
