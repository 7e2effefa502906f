id: syn-1477
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.12374687389227547, volume: 0.10255082221934482,
  height: 0.6795774647887325}
- {id: 1, label: LEG_B, length: 0.2902433762631312, volume: 0.2325521170529587, height: 0.25384867343596457}
- {id: 2, label: BODY, length: 0.08023029639845597, volume: 0.1477405153437783, height: 0.6206572769953052}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10641341722242621, volume: 0.1815356726660624,
  height: 0.8724981467753892}
- {id: 4, label: LEG_A, length: 0.28061342426670427, volume: 0.23565971772627214,
  height: 0.2861715749039693}
- {id: 5, label: ARM_A, length: 0.11875261195700684, volume: 0.09996115499158358,
  height: 0.6805040770941438}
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
