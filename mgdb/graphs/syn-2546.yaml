id: syn-2546
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1728709640648505, volume: 0.09231929333189702, height: 0.8437296946068876}
- {id: 1, label: LEG_B, length: 0.21291713522694766, volume: 0.2477647312291285, height: 0.4644952280886085}
- {id: 2, label: BODY, length: 0.07545721277719793, volume: 0.19939674674135516, height: 0.7039457758412009}
- {id: 3, label: HEAD, length: 0.12175076195582889, volume: 0.11030916729505548, height: 0.9307760141093477}
- {id: 4, label: ARM_A, length: 0.17323127153888476, volume: 0.09102660777765809,
  height: 0.8437296946068876}
- {id: 5, label: LEG_A, length: 0.24377265443629018, volume: 0.25918345362490575,
  height: 0.2740119574501126}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
