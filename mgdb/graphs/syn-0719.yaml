id: syn-0719
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18548423976781145, volume: 0.09979870749020021,
  height: 0.7922794117647057}
- {id: 1, label: LEG_B, length: 0.21564015502870928, volume: 0.25140375039728785,
  height: 0.2254050925925926}
- {id: 2, label: LOWBODY, length: 0.05886337416517282, volume: 0.06547303739802944,
  height: 0.47864583333333316}
- {id: 3, label: BODY, length: 0.05871837351619108, volume: 0.10922767242292615, height: 0.5459280303030303}
- {id: 4, label: HEAD, length: 0.08751745110686593, volume: 0.12448352579722427, height: 0.7724609375}
- {id: 5, label: LEG_A, length: 0.21546192062797584, volume: 0.2562771480029664, height: 0.23029279279279283}
- {id: 6, label: ARM_A, length: 0.1783144857872734, volume: 0.0933361584913656, height: 0.6923828124999999}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
