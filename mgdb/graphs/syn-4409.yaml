id: syn-4409
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1890
nodes:
- {id: 0, label: BODY_LEGS, length: 0.157907979759414, volume: 0.37859176805591516,
  height: 0.6366843033509699}
- {id: 1, label: ARM_B, length: 0.14988559244846927, volume: 0.0802485115195444, height: 0.8716283716283718}
- {id: 2, label: LEG_B, length: 0.22978940641557394, volume: 0.1522133057209423, height: 0.21191004117833384}
- {id: 3, label: BODY, length: 0.02595444105186416, volume: 0.02692208128397619, height: 0.8365800865800865}
- {id: 4, label: HEAD, length: 0.06863288868994773, volume: 0.1028993010613513, height: 0.9285714285714285}
- {id: 5, label: LEG_A, length: 0.2239942031973006, volume: 0.16916903960652346, height: 0.2292207792207792}
- {id: 6, label: ARM_A, length: 0.14383548843743035, volume: 0.08995599275174736,
  height: 0.774515339732731}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 5]
- [3, 4]
- [3, 6]
