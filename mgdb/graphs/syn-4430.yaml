id: syn-4430
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2520
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2520
nodes:
- {id: 0, label: ARM_A, length: 0.1679374364689747, volume: 0.11979500320307496, height: 0.7253333333333332}
- {id: 1, label: LEG_A, length: 0.2145129776687108, volume: 0.14490711082639335, height: 0.20800438596491222}
- {id: 2, label: HEAD, length: 0.08011030788679462, volume: 0.1073670723894939, height: 0.8999999999999998}
- {id: 3, label: BODY_LEGS, length: 0.13906984619173407, volume: 0.359513132607303,
  height: 0.6}
- {id: 4, label: BODY, length: 0.02672337665101821, volume: 0.0381806534272902, height: 0.7930555555555555}
- {id: 5, label: ARM_B, length: 0.16593386394298604, volume: 0.0777706598334401, height: 0.9193965517241379}
- {id: 6, label: LEG_B, length: 0.20571219118978148, volume: 0.1524663677130045, height: 0.21921296296296292}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
