id: syn-4520
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_A, length: 0.13191760836703414, volume: 0.10627487509526633,
  height: 0.8146031746031748}
- {id: 1, label: LEG_A, length: 0.12967189098191836, volume: 0.03582013718350411,
  height: 0.08214285714285716}
- {id: 2, label: LEG_B, length: 0.10862511941209618, volume: 0.06749089677364722,
  height: 0.2642857142857143}
- {id: 3, label: UNLABELED, length: 0.05514945635969958, volume: 0.00948429164196799,
  height: 0.2015873015873016}
- {id: 4, label: BODY_LEGS, length: 0.25726423156029044, volume: 0.5273096790583454,
  height: 0.564434523809524}
- {id: 5, label: HEAD_UPARM, length: 0.1139365602161707, volume: 0.17003980015242612,
  height: 0.8993650793650796}
- {id: 6, label: LEG_A, length: 0.07370754979471286, volume: 0.03692099246337539,
  height: 0.2922619047619048}
- {id: 7, label: LEG_B, length: 0.12972758330807763, volume: 0.046659327631467525,
  height: 0.15272108843537419}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [6, 7]
