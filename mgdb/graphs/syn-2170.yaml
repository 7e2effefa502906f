id: syn-2170
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.11392001426987286, volume: 0.08329082562121984,
  height: 0.8418615984405459}
- {id: 1, label: HEAD_UPARM, length: 0.04847534475821323, volume: 0.12045471106900822,
  height: 0.9338118022328548}
- {id: 2, label: LOWBODY, length: 0.013361958684231135, volume: 0.011367776725205858,
  height: 0.8450292397660819}
- {id: 3, label: LOWBODY, length: 0.07736770065343059, volume: 0.17248415069591194,
  height: 0.6776315789473685}
- {id: 4, label: LEG_B, length: 0.2448438863761394, volume: 0.22589812723165487, height: 0.26584317937701396}
- {id: 5, label: LOWBODY, length: 0.026723917368462236, volume: 0.024775923631858925,
  height: 0.8026315789473684}
- {id: 6, label: BODY, length: 0.07861548562189459, volume: 0.029221015812868904,
  height: 0.9126461988304093}
- {id: 7, label: ARM_A, length: 0.10936396755248484, volume: 0.09779202798221964,
  height: 0.8576754385964911}
- {id: 8, label: LEG_A, length: 0.2358445862274101, volume: 0.22720979377687095, height: 0.3472991689750693}
- {id: 9, label: UNLABELED, length: 0.05148313848786106, volume: 0.007505647453180791,
  height: 0.9191033138401559}
edges:
- [0, 3]
- [0, 5]
- [0, 6]
- [0, 7]
- [0, 9]
- [1, 2]
- [1, 6]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 8]
- [4, 8]
- [5, 7]
- [6, 7]
- [6, 9]
- [7, 9]
