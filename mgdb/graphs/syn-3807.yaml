id: syn-3807
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1710
nodes:
- {id: 0, label: ARM_A, length: 0.12845998138878223, volume: 0.09810537243706204,
  height: 0.7224224945926461}
- {id: 1, label: HEAD, length: 0.08969128792634348, volume: 0.1410589151310667, height: 0.9099804305283757}
- {id: 2, label: LEG_A, length: 0.23082825261890844, volume: 0.14780690371139374,
  height: 0.2022350396539293}
- {id: 3, label: BODY_LEGS, length: 0.17263348830641986, volume: 0.36244484817025696,
  height: 0.6238145416227606}
- {id: 4, label: LEG_B, length: 0.22926306370645577, volume: 0.13742538281858294,
  height: 0.20295602018745493}
- {id: 5, label: ARM_B, length: 0.1491239260530901, volume: 0.11315857773163769, height: 0.6901500326157861}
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
