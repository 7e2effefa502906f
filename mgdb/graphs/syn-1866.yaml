id: syn-1866
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.16620099701783192, volume: 0.09561419810444156,
  height: 0.7249809014514896}
- {id: 1, label: LOWBODY, length: 0.0710077481634287, volume: 0.04357926036052779,
  height: 0.6272727272727272}
- {id: 2, label: BODY, length: 0.05546050112075103, volume: 0.0301988477978071, height: 0.6964285714285713}
- {id: 3, label: BODY_LEGS, length: 0.40069511783027273, volume: 0.5317784798364616,
  height: 0.31266846361185974}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.14771305354076092, volume: 0.20637427987362944,
  height: 0.8824333561175665}
- {id: 5, label: ARM_A, length: 0.15892258232695472, volume: 0.09245493402713252,
  height: 0.721161191749427}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
