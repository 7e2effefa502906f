id: syn-0742
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+legs_together+kick_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: legs_together
  left_arm_pose: kick_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.21436806866372202, volume: 0.09439982396303222,
  height: 0.7701369863013697}
- {id: 1, label: BODY_LEGS, length: 0.4258290290849171, volume: 0.6972164154472438,
  height: 0.37773972602739725}
- {id: 2, label: HEAD, length: 0.10403130012416274, volume: 0.10771261965012652, height: 0.909491193737769}
- {id: 3, label: ARM_A, length: 0.25577160212719824, volume: 0.1006711409395973, height: 0.808861301369863}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
