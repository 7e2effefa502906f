id: syn-4642
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 645
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1420403794890286, volume: 0.3713443830570902,
  height: 0.6174363664075597}
- {id: 1, label: LEG_A, length: 0.18913568246216564, volume: 0.15904235727440144,
  height: 0.22233344455566678}
- {id: 2, label: LEG_B, length: 0.1961858210415801, volume: 0.17384898710865562, height: 0.21676954732510287}
- {id: 3, label: ARM_B, length: 0.18160350431597952, volume: 0.09370165745856351,
  height: 0.6706447187928668}
- {id: 4, label: HEAD, length: 0.08219155954641516, volume: 0.10836095764272559, height: 0.8880658436213992}
- {id: 5, label: ARM_A, length: 0.18600570296166752, volume: 0.09325966850828728,
  height: 0.9087167976056866}
- {id: 6, label: UNLABELED, length: 0.02283735018316327, volume: 0.00044198895027624304,
  height: 0.4948559670781893}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
