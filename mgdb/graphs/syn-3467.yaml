id: syn-3467
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: walk_r
nodes:
- {id: 0, label: LEG_B, length: 0.2885813513365352, volume: 0.24226456712211264, height: 0.2445267489711934}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.12215358109341574, volume: 0.20029409962624842,
  height: 0.8765432098765432}
- {id: 2, label: BODY_ARM, length: 0.09471555351317641, volume: 0.19974266282703268,
  height: 0.6538368433793271}
- {id: 3, label: LEG_A, length: 0.26762777511057173, volume: 0.2437350652533546, height: 0.27840400787260694}
- {id: 4, label: ARM_A, length: 0.2269217389463009, volume: 0.11396360517125177, height: 0.8330084470435347}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
