id: syn-3867
topology: ARM*2+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 780
nodes:
- {id: 0, label: BODY_LEGS, length: 0.12852649041622444, volume: 0.11316281971303806,
  height: 0.14529914529914528}
- {id: 1, label: LEG_A, length: 0.04624071582067071, volume: 0.031690580162195885,
  height: 0.24999999999999994}
- {id: 2, label: BODY_LEGS, length: 0.2768323158588461, volume: 0.5372426699937617,
  height: 0.6651031894934333}
- {id: 3, label: ARM_A, length: 0.2434497422777818, volume: 0.1040548970679975, height: 0.7653846153846154}
- {id: 4, label: ARM_B, length: 0.20151365756600484, volume: 0.10043668122270742,
  height: 0.8010355029585798}
- {id: 5, label: HEAD, length: 0.10343707806047221, volume: 0.11341235184029945, height: 0.9564102564102563}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
