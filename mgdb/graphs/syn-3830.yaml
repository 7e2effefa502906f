id: syn-3830
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2400
nodes:
- {id: 0, label: ARM_B, length: 0.17924715749190345, volume: 0.10995310057321522,
  height: 0.7632850241545893}
- {id: 1, label: LEG_B, length: 0.1792471574919034, volume: 0.11347055758207401, height: 0.18357487922705312}
- {id: 2, label: BODY_LEGS, length: 0.17948220242599636, volume: 0.4532308494007296,
  height: 0.5942028985507247}
- {id: 3, label: HEAD, length: 0.0775502955867717, volume: 0.11386138613861387, height: 0.9130434782608695}
- {id: 4, label: BODY, length: 0.016320932381589215, volume: 0.011985409067222513,
  height: 0.8115942028985507}
- {id: 5, label: LEG_A, length: 0.187407623682698, volume: 0.11216779572694112, height: 0.17718560074801304}
- {id: 6, label: ARM_A, length: 0.18074463093913792, volume: 0.08533090151120376,
  height: 0.7719806763285024}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
