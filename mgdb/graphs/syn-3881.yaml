id: syn-3881
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1200
nodes:
- {id: 0, label: LEG_B, length: 0.24204781113712842, volume: 0.19551444500760265,
  height: 0.3016178736517719}
- {id: 1, label: BODY, length: 0.10786931032744387, volume: 0.287886467308667, height: 0.7916251246261216}
- {id: 2, label: LEG_A, length: 0.20961492755551556, volume: 0.18449062341611758,
  height: 0.42721834496510463}
- {id: 3, label: ARM_A, length: 0.1827270066459911, volume: 0.10935124176381146, height: 0.8363530099357104}
- {id: 4, label: ARM_B, length: 0.17038959074435253, volume: 0.10339584389254941,
  height: 0.8262711864406781}
- {id: 5, label: HEAD, length: 0.08735135358956848, volume: 0.1193613786112519, height: 0.9766949152542372}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
