id: syn-3915
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2220
nodes:
- {id: 0, label: ARM_A, length: 0.16350263797593093, volume: 0.10594552121529596,
  height: 0.6415637860082306}
- {id: 1, label: LEG_A, length: 0.2009574641257243, volume: 0.15309062336301726, height: 0.1837448559670782}
- {id: 2, label: BODY_LEGS, length: 0.14343410968888626, volume: 0.37008905185961233,
  height: 0.5861031972143084}
- {id: 3, label: BODY, length: 0.0223600727293516, volume: 0.02357255107386066, height: 0.7602880658436213}
- {id: 4, label: LEG_B, length: 0.2018097294044721, volume: 0.15204295442640126, height: 0.19568984188867228}
- {id: 5, label: HEAD, length: 0.0847569877957064, volume: 0.11079099004714511, height: 0.87599451303155}
- {id: 6, label: ARM_B, length: 0.18317899827992842, volume: 0.08446830801466736,
  height: 0.8615425461303595}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
