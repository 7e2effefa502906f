id: syn-4696
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.11446038216343765, volume: 0.08094782544705278,
  height: 0.898526077097506}
- {id: 1, label: BODY, length: 0.020545120731172737, volume: 0.019501067039517258,
  height: 0.8154761904761906}
- {id: 2, label: HEAD, length: 0.1218033290752021, volume: 0.1153874457281625, height: 0.9312770562770561}
- {id: 3, label: LEG_B, length: 0.18395964893562045, volume: 0.13290161159761574,
  height: 0.18650793650793657}
- {id: 4, label: BODY_LEGS, length: 0.16714172525881804, volume: 0.4067996173375525,
  height: 0.6069023569023568}
- {id: 5, label: ARM_A, length: 0.1783984489445444, volume: 0.10059607035101921, height: 0.8708513708513707}
- {id: 6, label: LEG_A, length: 0.190067950482397, volume: 0.13503569063212895, height: 0.18650793650793657}
- {id: 7, label: UNLABELED, length: 0.023623394408807466, volume: 0.008830671866951212,
  height: 0.9238095238095239}
edges:
- [0, 1]
- [0, 2]
- [0, 7]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
