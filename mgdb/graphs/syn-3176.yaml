id: syn-3176
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1848445385804963, volume: 0.09632579457509956, height: 0.8504287419950071}
- {id: 1, label: LEG_B, length: 0.21162990933898598, volume: 0.2364565331730408, height: 0.46839532041208315}
- {id: 2, label: LOWBODY, length: 0.056996932833889125, volume: 0.10857314599143437,
  height: 0.6620327463700958}
- {id: 3, label: LOWBODY, length: 0.01734531826625068, volume: 0.014726876549703208,
  height: 0.7550200803212852}
- {id: 4, label: BODY, length: 0.01734531826625065, volume: 0.010744608911263057,
  height: 0.7941767068273093}
- {id: 5, label: LOWBODY, length: 0.049857403291372705, volume: 0.06191299120895635,
  height: 0.6915662650602411}
- {id: 6, label: HEAD, length: 0.07486177818700317, volume: 0.12472762792095575, height: 0.9036144578313253}
- {id: 7, label: LEG_A, length: 0.23990283386414613, volume: 0.24968066721767226,
  height: 0.26786390846404484}
- {id: 8, label: ARM_A, length: 0.14721596737160533, volume: 0.09685175445187467,
  height: 0.7033651848774407}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 7]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 8]
- [6, 8]
