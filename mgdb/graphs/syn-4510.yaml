id: syn-4510
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1635
nodes:
- {id: 0, label: ARM_B, length: 0.20438753911865531, volume: 0.10046503465824339,
  height: 0.7722681359044996}
- {id: 1, label: HEAD, length: 0.09927207219992575, volume: 0.1314380977450206, height: 0.7793560606060607}
- {id: 2, label: BODY, length: 0.061761167730206595, volume: 0.1305606738615425, height: 0.5542929292929292}
- {id: 3, label: LEG_B, length: 0.19773304982301768, volume: 0.2566464859173467, height: 0.28267045454545453}
- {id: 4, label: ARM_A, length: 0.19000055302444438, volume: 0.10608054751250329,
  height: 0.8055555555555556}
- {id: 5, label: LEG_A, length: 0.24684561810375028, volume: 0.2748091603053435, height: 0.25909090909090904}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
