id: syn-4713
topology: BODY+BODY_ARM+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 285
nodes:
- {id: 0, label: LOWARM_A, length: 0.06936515491683609, volume: 0.060168043292509264,
  height: 0.6141176470588235}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.18776601488410732, volume: 0.35723440615209345,
  height: 0.8294117647058823}
- {id: 2, label: BODY, length: 0.045240643802513476, volume: 0.03275420108231274,
  height: 0.62296918767507}
- {id: 3, label: LEG_B, length: 0.19724852801969076, volume: 0.08580176587866704,
  height: 0.14345351043643254}
- {id: 4, label: BODY_LEGS, length: 0.13444691580690582, volume: 0.26303047564796356,
  height: 0.44739982949701623}
- {id: 5, label: LEG_A, length: 0.21331331948305932, volume: 0.09185417260039876,
  height: 0.13547237076648844}
- {id: 6, label: BODY_ARM, length: 0.1526194230868872, volume: 0.10915693534605526,
  height: 0.5874883286647993}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
