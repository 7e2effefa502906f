id: syn-2330
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.015002403854869296, volume: 0.0005290205562273276,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.018680009846088783, volume: 0.0018137847642079807,
  height: 0.9122807017543858}
- {id: 2, label: ARM_B, length: 0.15058174023573223, volume: 0.10950725513905683,
  height: 0.8653962492437993}
- {id: 3, label: UNLABELED, length: 0.013724735634791535, volume: 0.0003778718258766627,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.021636340907708232, volume: 0.0010580411124546552,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.23176788977728027, volume: 0.24093107617896012,
  height: 0.2673572228443448}
- {id: 6, label: LOWBODY, length: 0.06990134639403547, volume: 0.1810006045949214,
  height: 0.6644736842105263}
- {id: 7, label: BODY, length: 0.01833258313982565, volume: 0.013754534461910519,
  height: 0.7828947368421052}
- {id: 8, label: LEG_A, length: 0.229698781639836, volume: 0.23858827085852477, height: 0.28289473684210525}
- {id: 9, label: HEAD, length: 0.07783937318402595, volume: 0.125, height: 0.9013157894736841}
- {id: 10, label: ARM_A, length: 0.15283479538580674, volume: 0.08743954050785974,
  height: 0.7349624060150376}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 9]
- [7, 10]
- [9, 10]
