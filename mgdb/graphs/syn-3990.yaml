id: syn-3990
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 150
nodes:
- {id: 0, label: BODY_ARM, length: 0.10777229990286818, volume: 0.22712459262973178,
  height: 0.6928571428571428}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.11736466163623857, volume: 0.21358736525444974,
  height: 0.9117647058823529}
- {id: 2, label: ARM_A, length: 0.1715385320515846, volume: 0.10754575081474055, height: 0.6782857142857143}
- {id: 3, label: LEG_A, length: 0.3034811327489779, volume: 0.2508147405364753, height: 0.28634920634920624}
- {id: 4, label: LEG_B, length: 0.2998433736603308, volume: 0.20092755076460267, height: 0.26832298136645955}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
