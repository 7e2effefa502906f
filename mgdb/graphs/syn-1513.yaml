id: syn-1513
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.183978980826257, volume: 0.09430629161570865, height: 0.8290598290598291}
- {id: 1, label: LEG_B, length: 0.25049890168988076, volume: 0.26307922272047835,
  height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.07143587930037283, volume: 0.18344883815735835, height: 0.6730769230769231}
- {id: 3, label: UNLABELED, length: 0.015515015882125064, volume: 0.008560945780676723,
  height: 0.7834757834757834}
- {id: 4, label: LEG_A, length: 0.20678547080910656, volume: 0.24554966707433076,
  height: 0.4687304565353346}
- {id: 5, label: HEAD, length: 0.07738101654146988, volume: 0.10843864655523848, height: 0.9033119658119658}
- {id: 6, label: ARM_A, length: 0.1674181072944777, volume: 0.09580105992662047, height: 0.7318376068376068}
- {id: 7, label: UNLABELED, length: 0.02698662765631005, volume: 0.0008153281695882593,
  height: 0.5666666666666665}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
