id: syn-3761
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.1371133298120787, volume: 0.09590448067787906, height: 0.7201607915893627}
- {id: 1, label: HEAD, length: 0.09637630093567974, volume: 0.15149569906278085, height: 0.9021915584415583}
- {id: 2, label: LEG_B, length: 0.22558150151684234, volume: 0.12235203492104249,
  height: 0.1789321789321789}
- {id: 3, label: BODY_LEGS, length: 0.18824589538644088, volume: 0.4117344973680832,
  height: 0.5976120653540009}
- {id: 4, label: ARM_A, length: 0.14250682215020774, volume: 0.09423546026447555,
  height: 0.7332015810276677}
- {id: 5, label: LEG_A, length: 0.21017615019875072, volume: 0.12427782770573885,
  height: 0.18404452690166975}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
