id: syn-2471
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.2269128196344521, volume: 0.11122183044611375, height: 0.8008040935672512}
- {id: 1, label: LEG_B, length: 0.2884286027081483, volume: 0.25325770351065463, height: 0.28289473684210525}
- {id: 2, label: BODY_ARM, length: 0.08943410747638737, volume: 0.20665338034646635,
  height: 0.6710526315789473}
- {id: 3, label: HEAD_UPARM, length: 0.10471438134561165, volume: 0.19201287751034798,
  height: 0.888157894736842}
- {id: 4, label: LEG_A, length: 0.29051008883540047, volume: 0.23685420818641728,
  height: 0.2673572228443448}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
