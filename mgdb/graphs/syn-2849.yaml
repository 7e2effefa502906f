id: syn-2849
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+legs_together+kick_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: legs_together
  left_arm_pose: kick_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.20261016341323448, volume: 0.08581862446743761,
  height: 0.7732358003442339}
- {id: 1, label: UNLABELED, length: 0.01733321726720595, volume: 0.008622438628525056,
  height: 0.7951807228915664}
- {id: 2, label: HEAD, length: 0.1041200018365876, volume: 0.10296206127003449, height: 0.9036144578313253}
- {id: 3, label: BODY_LEGS, length: 0.42805198806812556, volume: 0.7109961452627308,
  height: 0.3693631669535284}
- {id: 4, label: ARM_A, length: 0.2478846294148464, volume: 0.09160073037127206, height: 0.8015218769816106}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
