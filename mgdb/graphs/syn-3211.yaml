id: syn-3211
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.24138974676647815, volume: 0.255528827500582, height: 0.2719551282051282}
- {id: 1, label: LOWBODY, length: 0.06795186992693364, volume: 0.14859936369985255,
  height: 0.6806547619047618}
- {id: 2, label: ARM_B, length: 0.17267361802713851, volume: 0.117715527275549, height: 0.8040441176470589}
- {id: 3, label: HEAD, length: 0.08437311912476922, volume: 0.1223713820128812, height: 0.8937499999999999}
- {id: 4, label: LEG_A, length: 0.21531225245832492, volume: 0.25118336307907196,
  height: 0.48537037037037034}
- {id: 5, label: BODY, length: 0.010693445641088735, volume: 0.011251648948552805,
  height: 0.7749999999999999}
- {id: 6, label: ARM_A, length: 0.1763924253174579, volume: 0.09257391169395515, height: 0.8607638888888889}
- {id: 7, label: UNLABELED, length: 0.014984742317355628, volume: 0.00031039031582214634,
  height: 0.859375}
- {id: 8, label: UNLABELED, length: 0.01622878042045329, volume: 0.0004655854737332195,
  height: 0.8499999999999999}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
