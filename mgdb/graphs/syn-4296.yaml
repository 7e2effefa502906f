id: syn-4296
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.17190215354167915, volume: 0.11092239351972825,
  height: 0.7067307692307693}
- {id: 1, label: BODY, length: 0.02246152811763745, volume: 0.01397961850013065, height: 0.8125}
- {id: 2, label: BODY_LEGS, length: 0.13981907710646096, volume: 0.323490985105827,
  height: 0.6458333333333335}
- {id: 3, label: HEAD, length: 0.0857658955652014, volume: 0.12176639665534361, height: 0.9166666666666666}
- {id: 4, label: LEG_B, length: 0.2484001183675135, volume: 0.1818656911418866, height: 0.23159722222222223}
- {id: 5, label: ARM_A, length: 0.11603783022048063, volume: 0.08544551868304154,
  height: 0.7484567901234568}
- {id: 6, label: LEG_A, length: 0.21561339708102673, volume: 0.16252939639404235,
  height: 0.269047619047619}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
