id: syn-4469
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.228436311902024, volume: 0.0889317663567795, height: 0.14501825769431403}
- {id: 1, label: BODY_LEGS, length: 0.3474082895101223, volume: 0.5988423083669531,
  height: 0.6063044936284373}
- {id: 2, label: LEG_A, length: 0.23928599725768496, volume: 0.09358007367128574,
  height: 0.13453132588635255}
- {id: 3, label: HEAD_UPARM, length: 0.11195698844488933, volume: 0.1601473425714787,
  height: 0.9544962080173348}
- {id: 4, label: ARM_A, length: 0.07291241288527943, volume: 0.058498509033502885,
  height: 0.8999999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
