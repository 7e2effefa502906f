id: syn-4298
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_A, length: 0.11987233361838172, volume: 0.07204838285564028,
  height: 0.7777777777777776}
- {id: 1, label: HEAD, length: 0.08373872993144253, volume: 0.14330791480410202, height: 0.937062937062937}
- {id: 2, label: BODY, length: 0.03419572118633736, volume: 0.03602419142782014, height: 0.8323232323232321}
- {id: 3, label: ARM_B, length: 0.19599787192522236, volume: 0.13134367604522743,
  height: 0.7610588645071402}
- {id: 4, label: BODY_LEGS, length: 0.41119306025197866, volume: 0.24822508545884828,
  height: 0.21464646464646467}
- {id: 5, label: BODY_LEGS, length: 0.15500228308663752, volume: 0.3690507494083618,
  height: 0.6216512955643391}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
