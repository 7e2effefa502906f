id: syn-3988
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4410
nodes:
- {id: 0, label: BODY_LEGS, length: 0.151516684728548, volume: 0.3533408833522084,
  height: 0.6103896103896104}
- {id: 1, label: HEAD_UPARM, length: 0.09055807428264026, volume: 0.16534541336353342,
  height: 0.9085137085137084}
- {id: 2, label: BODY, length: 0.016057095202657117, volume: 0.01082169372090097,
  height: 0.7936507936507937}
- {id: 3, label: ARM_A, length: 0.17492419558557198, volume: 0.1280986535799673, height: 0.6748608534322819}
- {id: 4, label: ARM_B, length: 0.12159555978987954, volume: 0.06543349691707563,
  height: 0.695045695045695}
- {id: 5, label: LEG_B, length: 0.21902298143391144, volume: 0.12923115641122437,
  height: 0.20334928229665067}
- {id: 6, label: LEG_A, length: 0.2263254089767917, volume: 0.14772870265508997, height: 0.20954720954720957}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [5, 6]
