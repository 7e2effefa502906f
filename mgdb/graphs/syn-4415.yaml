id: syn-4415
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2070
nodes:
- {id: 0, label: LEG_B, length: 0.1976136157352181, volume: 0.15182707153885744, height: 0.20602493074792239}
- {id: 1, label: BODY_LEGS, length: 0.14808347199491947, volume: 0.407874420998456,
  height: 0.6315789473684209}
- {id: 2, label: LEG_A, length: 0.2030962935826683, volume: 0.14668039114770973, height: 0.20602493074792239}
- {id: 3, label: UNLABELED, length: 0.012197559422607153, volume: 0.00514668039114771,
  height: 0.8289473684210527}
- {id: 4, label: HEAD, length: 0.06562456989511603, volume: 0.10177560473494596, height: 0.9210526315789473}
- {id: 5, label: ARM_A, length: 0.1905891114169458, volume: 0.08813690169840452, height: 0.8612440191387559}
- {id: 6, label: ARM_B, length: 0.1827953779525251, volume: 0.09855892949047863, height: 0.7249575551782683}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
