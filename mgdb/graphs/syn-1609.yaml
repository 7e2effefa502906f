id: syn-1609
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1872820419404185, volume: 0.09596424345997107, height: 0.8003565062388591}
- {id: 1, label: LEG_B, length: 0.23169390088743735, volume: 0.26291573550677005,
  height: 0.21705426356589144}
- {id: 2, label: BODY, length: 0.0745366762937257, volume: 0.19495201787827, height: 0.5378787878787878}
- {id: 3, label: UNLABELED, length: 0.014079014282303294, volume: 0.008150387800709872,
  height: 0.6666666666666665}
- {id: 4, label: HEAD, length: 0.08271858619595271, volume: 0.10595504140922835, height: 0.803030303030303}
- {id: 5, label: LEG_A, length: 0.23496970754678806, volume: 0.24911265939266464,
  height: 0.21705426356589144}
- {id: 6, label: ARM_A, length: 0.1747200728533743, volume: 0.08294991455238596, height: 0.7536656891495599}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
