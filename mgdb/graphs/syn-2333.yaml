id: syn-2333
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20484595679427375, volume: 0.10886661526599847,
  height: 0.8294573643410853}
- {id: 1, label: LEG_B, length: 0.20667186121022477, volume: 0.2447956823438705, height: 0.4244186046511627}
- {id: 2, label: BODY, length: 0.07405649301022055, volume: 0.15851966075558985, height: 0.6054263565891473}
- {id: 3, label: HEAD, length: 0.08961225471891651, volume: 0.13122590593677722, height: 0.8074935400516796}
- {id: 4, label: LEG_A, length: 0.2336707901091404, volume: 0.24710871241326138, height: 0.2507267441860465}
- {id: 5, label: ARM_A, length: 0.1678489016117632, volume: 0.10855821125674635, height: 0.6801607809359747}
- {id: 6, label: UNLABELED, length: 0.023293742545460773, volume: 0.0009252120277563609,
  height: 0.5862403100775194}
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
- [5, 6]
