id: syn-4600
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 825
nodes:
- {id: 0, label: LEG_B, length: 0.21669029725006175, volume: 0.14251030017657446,
  height: 0.20551864156515318}
- {id: 1, label: LOWARM_A, length: 0.11954676759127629, volume: 0.08637433784579163,
  height: 0.6857558139534885}
- {id: 2, label: HEAD_UPARM, length: 0.10225002249623161, volume: 0.1918775750441436,
  height: 0.8944308445532436}
- {id: 3, label: BODY_LEGS, length: 0.14636776804449092, volume: 0.3258534432018834,
  height: 0.6050100488084985}
- {id: 4, label: LEG_A, length: 0.21532182484297918, volume: 0.13986168334314303,
  height: 0.2060723514211886}
- {id: 5, label: ARM_A, length: 0.152910202336613, volume: 0.11102118893466745, height: 0.7406976744186047}
- {id: 6, label: UNLABELED, length: 0.029348915316910484, volume: 0.0016921718658034137,
  height: 0.6116279069767442}
- {id: 7, label: UNLABELED, length: 0.01756420212143677, volume: 0.0008092995879929369,
  height: 0.5988372093023256}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
