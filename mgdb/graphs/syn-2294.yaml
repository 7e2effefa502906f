id: syn-2294
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18899423435602147, volume: 0.1386464553667126, height: 0.9144610663598005}
- {id: 1, label: LEG_B, length: 0.24259171137507177, volume: 0.2527943653345583, height: 0.27294303797468356}
- {id: 2, label: BODY, length: 0.07267976446393584, volume: 0.14928801102434544, height: 0.6590717299578059}
- {id: 3, label: HEAD, length: 0.09180917438359033, volume: 0.09255856683509417, height: 0.8790436005625878}
- {id: 4, label: LEG_A, length: 0.21493088106535904, volume: 0.23465013014852243,
  height: 0.46234177215189864}
- {id: 5, label: ARM_A, length: 0.18899423435602145, volume: 0.1320624712907671, height: 0.9144610663598005}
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
