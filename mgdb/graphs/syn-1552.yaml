id: syn-1552
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: LEG_B, length: 0.22642747031513136, volume: 0.2403225806451613, height: 0.3893459915611814}
- {id: 1, label: HEAD_UPARM, length: 0.2524979787386439, volume: 0.21451612903225806,
  height: 0.8890385133315376}
- {id: 2, label: BODY, length: 0.07112398498695176, volume: 0.19395161290322582, height: 0.6640295358649789}
- {id: 3, label: UNLABELED, length: 0.013539055052058926, volume: 0.006720430107526882,
  height: 0.7721518987341771}
- {id: 4, label: LEG_A, length: 0.24907341185764317, volume: 0.25739247311827956,
  height: 0.25071729957805905}
- {id: 5, label: ARM_A, length: 0.1873380990495709, volume: 0.08709677419354839, height: 0.818917018284107}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
