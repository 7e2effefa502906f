id: syn-4218
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.17397619073354081, volume: 0.10218293826168476,
  height: 0.7450090744101633}
- {id: 1, label: LEG_B, length: 0.2432905470713053, volume: 0.24226597026918442, height: 0.2709330143540669}
- {id: 2, label: BODY, length: 0.09085775104820924, volume: 0.2047676443015937, height: 0.6586687306501549}
- {id: 3, label: HEAD, length: 0.0949058821493388, volume: 0.11972679791080756, height: 0.8939628482972135}
- {id: 4, label: LEG_A, length: 0.21553965251442128, volume: 0.2410606669345119, height: 0.35139318885448906}
- {id: 5, label: ARM_A, length: 0.18142997648318443, volume: 0.08999598232221775,
  height: 0.7308998302207128}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
