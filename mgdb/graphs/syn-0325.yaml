id: syn-0325
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together+lunge_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2280878815985191, volume: 0.09358935591170245, height: 0.7583170254403132}
- {id: 1, label: HEAD, length: 0.11303027767636198, volume: 0.10492893861505896, height: 0.9031963470319636}
- {id: 2, label: BODY_LEGS, length: 0.4256944099669337, volume: 0.7156032657998186,
  height: 0.36544410075121514}
- {id: 3, label: ARM_A, length: 0.23318743075818535, volume: 0.08587843967342003,
  height: 0.8647812638091033}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
