id: syn-4683
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 465
nodes:
- {id: 0, label: UNLABELED, length: 0.013897684036498556, volume: 0.0006115740386820578,
  height: 0.9402173913043478}
- {id: 1, label: LOWARM_A, length: 0.09118966225551416, volume: 0.02232245241189511,
  height: 0.8327294685990339}
- {id: 2, label: UNLABELED, length: 0.016205264389908013, volume: 0.00038223377417628617,
  height: 0.9402173913043478}
- {id: 3, label: HEAD, length: 0.10815933979303287, volume: 0.12820120785872638, height: 0.7588315217391304}
- {id: 4, label: ARM_A, length: 0.07789793846137245, volume: 0.0899013836862625, height: 0.6960144927536231}
- {id: 5, label: LEG_A, length: 0.22150681094774208, volume: 0.2531152052595367, height: 0.22353497164461245}
- {id: 6, label: BODY, length: 0.07550113118183152, volume: 0.179802767372525, height: 0.5600845410628018}
- {id: 7, label: LEG_B, length: 0.21831841361803805, volume: 0.23958412965369616,
  height: 0.2284921369102682}
- {id: 8, label: ARM_B, length: 0.17732375531606218, volume: 0.08607904594449965,
  height: 0.8259316770186336}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
