id: syn-2320
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.015200929257249874, volume: 0.0005300219580525478,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.018927200663443316, volume: 0.0018172181418944498,
  height: 0.9122807017543858}
- {id: 2, label: ARM_B, length: 0.1497474456874402, volume: 0.10721587037177253, height: 0.868890977443609}
- {id: 3, label: UNLABELED, length: 0.013906353773512665, volume: 0.00037858711289467706,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.02192265257657802, volume: 0.0010600439161050955,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.23483485251352193, volume: 0.24138714318164609,
  height: 0.2673572228443448}
- {id: 6, label: BODY, length: 0.07375961610126032, volume: 0.18316044521844477, height: 0.6650219298245613}
- {id: 7, label: UNLABELED, length: 0.01445367242225415, volume: 0.005981676383735896,
  height: 0.7880116959064326}
- {id: 8, label: LEG_A, length: 0.2327383640622607, volume: 0.23828272885590973, height: 0.28289473684210525}
- {id: 9, label: HEAD, length: 0.07380804345250228, volume: 0.12228363746498068, height: 0.9013157894736841}
- {id: 10, label: ARM_A, length: 0.15070086948997657, volume: 0.09790262739456349,
  height: 0.8476874003189792}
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
