id: syn-4709
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2625
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2625
nodes:
- {id: 0, label: ARM_A, length: 0.11414841851176225, volume: 0.07636919048658083,
  height: 0.7232323232323232}
- {id: 1, label: HEAD, length: 0.08436431535793405, volume: 0.12277256527747472, height: 0.8444444444444443}
- {id: 2, label: BODY, length: 0.02947861709731593, volume: 0.026183722452542003,
  height: 0.7444444444444445}
- {id: 3, label: LEG_A, length: 0.215891701440572, volume: 0.1537566368463161, height: 0.1959259259259259}
- {id: 4, label: BODY_LEGS, length: 0.1388784315893737, volume: 0.3334060658957015,
  height: 0.5719576719576719}
- {id: 5, label: ARM_B, length: 0.194257861990578, volume: 0.1296821587024511, height: 0.8577777777777778}
- {id: 6, label: LEG_B, length: 0.22298065401246397, volume: 0.15782966033893375,
  height: 0.20117434507678403}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
