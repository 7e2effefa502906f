id: syn-4595
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.1848286738021523, volume: 0.12542080276219253, height: 0.7709096459096458}
- {id: 1, label: BODY_LEGS, length: 0.19974722934948502, volume: 0.46827794561933545,
  height: 0.5512820512820512}
- {id: 2, label: LEG_B, length: 0.15871624414843755, volume: 0.08329736728528271,
  height: 0.17324128862590407}
- {id: 3, label: BODY, length: 0.017592398836963907, volume: 0.016141562365127322,
  height: 0.7806267806267806}
- {id: 4, label: HEAD, length: 0.09701205740510478, volume: 0.12947777298230473, height: 0.8974358974358974}
- {id: 5, label: LEG_A, length: 0.17072869038982438, volume: 0.08744065602071646,
  height: 0.16132478632478633}
- {id: 6, label: ARM_A, length: 0.17137470606803207, volume: 0.08994389296504102,
  height: 0.7512820512820512}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
