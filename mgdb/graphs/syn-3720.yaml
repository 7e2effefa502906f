id: syn-3720
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09134522909802996, volume: 0.08512808206851041,
  height: 0.7065743944636679}
- {id: 1, label: LEG_B, length: 0.22207330966607441, volume: 0.22712820205171275,
  height: 0.3885088919288645}
- {id: 2, label: HEAD_UPARM, length: 0.1781105772707006, volume: 0.1885536024956506,
  height: 0.9199346405228757}
- {id: 3, label: LOWBODY, length: 0.03115483610901335, volume: 0.04469374287599736,
  height: 0.5882352941176471}
- {id: 4, label: BODY, length: 0.0490701905763762, volume: 0.060351550782890395, height: 0.6834224598930482}
- {id: 5, label: LEG_A, length: 0.2398098956259546, volume: 0.23714679944807726, height: 0.26561085972850673}
- {id: 6, label: LOWBODY, length: 0.05964465767298073, volume: 0.05969164316995621,
  height: 0.6009803921568628}
- {id: 7, label: ARM_A, length: 0.09868326863917103, volume: 0.09346691463195153,
  height: 0.8332179930795848}
- {id: 8, label: UNLABELED, length: 0.030108035341699077, volume: 0.0038394624752534643,
  height: 0.9235294117647059}
edges:
- [0, 2]
- [0, 4]
- [0, 7]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [7, 8]
