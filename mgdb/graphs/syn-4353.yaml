id: syn-4353
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.17111348343994842, volume: 0.0897218231683427, height: 0.8620689655172413}
- {id: 1, label: HEAD, length: 0.08615682498099132, volume: 0.11466631840146271, height: 0.8365253077975378}
- {id: 2, label: BODY_LEGS, length: 0.14878377581489002, volume: 0.3917983544469113,
  height: 0.5701981050818261}
- {id: 3, label: ARM_A, length: 0.19293582089087338, volume: 0.09442340342170563,
  height: 0.8329809725158563}
- {id: 4, label: LEG_B, length: 0.20550070372623114, volume: 0.1563275434243176, height: 0.19886702444841978}
- {id: 5, label: LEG_A, length: 0.19550939114706575, volume: 0.15306255713726002,
  height: 0.20993086109365178}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
