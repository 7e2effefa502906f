id: syn-1875
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18228395245586593, volume: 0.12670454545454546,
  height: 0.9059425423061788}
- {id: 1, label: LEG_B, length: 0.21232787227472996, volume: 0.23484848484848486,
  height: 0.2858252858252857}
- {id: 2, label: BODY, length: 0.079933752460891, volume: 0.19507575757575757, height: 0.6496052966641203}
- {id: 3, label: HEAD, length: 0.07847202325856344, volume: 0.08446969696969697, height: 0.8758116883116882}
- {id: 4, label: LEG_A, length: 0.26161649861797176, volume: 0.23844696969696969,
  height: 0.25043750575665463}
- {id: 5, label: ARM_A, length: 0.18536590093197788, volume: 0.12045454545454545,
  height: 0.9059425423061788}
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
