id: syn-3896
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1650
nodes:
- {id: 0, label: ARM_B, length: 0.17766235814520903, volume: 0.1008668242710796, height: 0.7014423076923078}
- {id: 1, label: LEG_B, length: 0.1819734942762871, volume: 0.13028631468347782, height: 0.2435344827586207}
- {id: 2, label: BODY_LEGS, length: 0.16923364436690358, volume: 0.4084581034935645,
  height: 0.5937499999999999}
- {id: 3, label: LEG_A, length: 0.21968614828592892, volume: 0.1321250328342527, height: 0.18986486486486487}
- {id: 4, label: BODY, length: 0.015067333900480106, volume: 0.0169424743892829, height: 0.7875}
- {id: 5, label: HEAD, length: 0.08852527122986655, volume: 0.11111111111111112, height: 0.8999999999999999}
- {id: 6, label: ARM_A, length: 0.14785174979532476, volume: 0.10021013921723142,
  height: 0.6999999999999998}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
