id: syn-0740
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03413277522491421, volume: 0.002678870409643934,
  height: 0.6971428571428572}
- {id: 1, label: UNLABELED, length: 0.02187139580848713, volume: 0.0008929568032146446,
  height: 0.6928571428571428}
- {id: 2, label: ARM_B, length: 0.18947790607987766, volume: 0.07523161067083381,
  height: 0.8037037037037038}
- {id: 3, label: BODY, length: 0.028746607734099375, volume: 0.029579194106485105,
  height: 0.7916666666666666}
- {id: 4, label: HEAD, length: 0.10156273293040066, volume: 0.12166536443799535, height: 0.9071428571428573}
- {id: 5, label: BODY_LEGS, length: 0.3786304218438469, volume: 0.666034155597723,
  height: 0.36522108843537415}
- {id: 6, label: ARM_A, length: 0.24557816037837413, volume: 0.10391784797410428,
  height: 0.8553221288515406}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
