id: syn-3828
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2340
nodes:
- {id: 0, label: ARM_B, length: 0.13261494535285095, volume: 0.09471534337503192,
  height: 0.7128427128427128}
- {id: 1, label: LEG_B, length: 0.2004247146385053, volume: 0.09956599438345673, height: 0.15877670716380388}
- {id: 2, label: BODY, length: 0.02268481265520002, volume: 0.01391370947153434, height: 0.7987012987012987}
- {id: 3, label: HEAD, length: 0.09478874606299725, volume: 0.1451365841205004, height: 0.9090909090909092}
- {id: 4, label: BODY_LEGS, length: 0.20523808722878895, volume: 0.45111054378350784,
  height: 0.5649350649350647}
- {id: 5, label: LEG_A, length: 0.2096857506244838, volume: 0.1028848608629053, height: 0.15340909090909088}
- {id: 6, label: ARM_A, length: 0.1345629434371736, volume: 0.09267296400306357, height: 0.7306903622693095}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
