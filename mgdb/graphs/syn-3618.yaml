id: syn-3618
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.049328450374441196, volume: 0.038996880249580035,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.16879184428700506, volume: 0.13834893208543317,
  height: 0.6864814814814814}
- {id: 2, label: BODY, length: 0.02070157968974286, volume: 0.013918886489080873,
  height: 0.7549999999999999}
- {id: 3, label: LEG_B, length: 0.22588621870531947, volume: 0.214842812574994, height: 0.25674074074074077}
- {id: 4, label: LOWBODY, length: 0.06569199782218271, volume: 0.1253899688024958,
  height: 0.6275555555555555}
- {id: 5, label: HEAD, length: 0.08650827102510635, volume: 0.12856971442284618, height: 0.8789473684210525}
- {id: 6, label: LEG_A, length: 0.21866500041842432, volume: 0.23968082553395728,
  height: 0.27652777777777776}
- {id: 7, label: ARM_A, length: 0.16442663767777801, volume: 0.10025197984161267,
  height: 0.7982857142857144}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
