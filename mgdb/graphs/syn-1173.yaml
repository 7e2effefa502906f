id: syn-1173
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17231182756560087, volume: 0.10719839019482301,
  height: 0.835801393728223}
- {id: 1, label: BODY, length: 0.0557832999842027, volume: 0.1097594438854843, height: 0.6036585365853657}
- {id: 2, label: UNLABELED, length: 0.013367568679974311, volume: 0.005579438397512119,
  height: 0.6707317073170731}
- {id: 3, label: HEAD, length: 0.09046858955383855, volume: 0.13116253544315373, height: 0.774390243902439}
- {id: 4, label: ARM_A, length: 0.18291088212397566, volume: 0.10683252538187138,
  height: 0.7346509671993273}
- {id: 5, label: BODY_LEGS, length: 0.2838979406047356, volume: 0.34537638342632393,
  height: 0.26903932304629175}
- {id: 6, label: LEG_A, length: 0.20125989148767218, volume: 0.1940912832708314, height: 0.39705882352941174}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
