id: syn-3739
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_r+head_on_shoulder_l+rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.1678215763336626, volume: 0.1243985029406523, height: 0.7752453308008861}
- {id: 1, label: LEG_B, length: 0.27292790309582715, volume: 0.2420840016633993, height: 0.26018099547511303}
- {id: 2, label: BODY, length: 0.08005740721517378, volume: 0.17103308976415377, height: 0.6799899446958271}
- {id: 3, label: HEAD_UPARM, length: 0.23180964274174226, volume: 0.22366779540188916,
  height: 0.9454156954156954}
- {id: 4, label: LEG_A, length: 0.24738347061359434, volume: 0.23881661022990558,
  height: 0.2892976588628763}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
