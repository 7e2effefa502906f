id: syn-3819
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2070
nodes:
- {id: 0, label: ARM_B, length: 0.16347288874492993, volume: 0.10981338072870381,
  height: 0.6493506493506493}
- {id: 1, label: HEAD_UPARM, length: 0.10136001677227262, volume: 0.1758283610511616,
  height: 0.9017857142857142}
- {id: 2, label: LEG_B, length: 0.19647037492813788, volume: 0.0897549828614955, height: 0.14746543778801838}
- {id: 3, label: BODY_LEGS, length: 0.21023220027018638, volume: 0.42922432398121113,
  height: 0.558812615955473}
- {id: 4, label: LEG_A, length: 0.19186319024875276, volume: 0.09635648089374127,
  height: 0.1519480519480519}
- {id: 5, label: ARM_A, length: 0.13660132903572056, volume: 0.09902247048368668,
  height: 0.7136363636363636}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
