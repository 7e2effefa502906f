id: syn-3619
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1869565880846957, volume: 0.10180981780763876, height: 0.8586382113821136}
- {id: 1, label: BODY, length: 0.013549354787845599, volume: 0.011803159615035409,
  height: 0.7749999999999999}
- {id: 2, label: HEAD, length: 0.07758450129868645, volume: 0.13044004600205797, height: 0.8995098039215685}
- {id: 3, label: LEG_B, length: 0.22070856482530363, volume: 0.23376308940136795,
  height: 0.27759433962264146}
- {id: 4, label: LOWBODY, length: 0.0671818518200442, volume: 0.1638520670661582,
  height: 0.6693452380952382}
- {id: 5, label: LEG_A, length: 0.22299242582472867, volume: 0.25634041522910234,
  height: 0.2778301886792452}
- {id: 6, label: ARM_A, length: 0.16143465836535315, volume: 0.09920706978996428,
  height: 0.8535539215686274}
- {id: 7, label: UNLABELED, length: 0.022428654624717246, volume: 0.0009079353550027237,
  height: 0.8604166666666666}
- {id: 8, label: UNLABELED, length: 0.027163400368625266, volume: 0.0018763997336722958,
  height: 0.8446428571428571}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
