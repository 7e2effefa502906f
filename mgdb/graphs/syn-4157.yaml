id: syn-4157
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_B, length: 0.215900803304577, volume: 0.17894169920560118, height: 0.19380116959064328}
- {id: 1, label: ARM_B, length: 0.16969343795806863, volume: 0.09034603473811768,
  height: 0.7733333333333331}
- {id: 2, label: BODY, length: 0.01720836853413939, volume: 0.022889457385216104,
  height: 0.7266666666666666}
- {id: 3, label: HEAD, length: 0.08231815176532156, volume: 0.11458193079305239, height: 0.8466666666666667}
- {id: 4, label: LEG_A, length: 0.19158302080088246, volume: 0.17153628652214892,
  height: 0.19777777777777775}
- {id: 5, label: LOWBODY, length: 0.11458066764318821, volume: 0.3205870472599973,
  height: 0.5596135265700483}
- {id: 6, label: ARM_A, length: 0.20871554999382283, volume: 0.10111754409586643,
  height: 0.8218518518518518}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
