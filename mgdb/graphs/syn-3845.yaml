id: syn-3845
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.11213440488655108, volume: 0.0802335914688333, height: 0.6770833333333333}
- {id: 1, label: ARM_B, length: 0.046447178602936456, volume: 0.0803605433540688,
  height: 0.7837837837837838}
- {id: 2, label: HEAD_UPARM, length: 0.08416266150886571, volume: 0.16021327916719563,
  height: 0.9182259182259181}
- {id: 3, label: LEG_A, length: 0.24937126287437497, volume: 0.1668147771994414, height: 0.23076923076923078}
- {id: 4, label: BODY, length: 0.12328520305756037, volume: 0.2502221657991621, height: 0.6085822664770033}
- {id: 5, label: ARM_A, length: 0.14090134849133062, volume: 0.10486225720451947,
  height: 0.7184684684684686}
- {id: 6, label: LEG_B, length: 0.24369794057838085, volume: 0.15729338580677923,
  height: 0.2368421052631579}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
