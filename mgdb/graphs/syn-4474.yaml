id: syn-4474
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 915
nodes:
- {id: 0, label: ARM_B, length: 0.14074266474727973, volume: 0.11026020363762945,
  height: 0.7309151256519677}
- {id: 1, label: LEG_B, length: 0.19847320942339955, volume: 0.11078235140544775,
  height: 0.17707362534948742}
- {id: 2, label: LEG_A, length: 0.21143740273143607, volume: 0.10912888347402315,
  height: 0.16564952048823012}
- {id: 3, label: BODY, length: 0.02544129370092665, volume: 0.016882777826124795,
  height: 0.7961711711711711}
- {id: 4, label: BODY_LEGS, length: 0.2067373191535209, volume: 0.4105821947611174,
  height: 0.5678581807614065}
- {id: 5, label: HEAD_UPARM, length: 0.09630047282926267, volume: 0.16708728570185363,
  height: 0.9054054054054054}
- {id: 6, label: ARM_A, length: 0.12086763741417429, volume: 0.07527630319380385,
  height: 0.717117117117117}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
