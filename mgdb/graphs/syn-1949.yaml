id: syn-1949
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.21400075359892157, volume: 0.23486203974008857,
  height: 0.2934472934472933}
- {id: 1, label: ARM_B, length: 0.19254929391561362, volume: 0.11008569545154911,
  height: 0.7985185185185184}
- {id: 2, label: BODY, length: 0.08153673665090932, volume: 0.20293812976739808, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07725604598558448, volume: 0.11743101987004428, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.26367771342669993, volume: 0.23881721442697057,
  height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.170979456422271, volume: 0.09586590074394954, height: 0.6726881720430106}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
