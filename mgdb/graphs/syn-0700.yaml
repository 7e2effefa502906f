id: syn-0700
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16834345129941905, volume: 0.10508211273857078,
  height: 0.8446061643835617}
- {id: 1, label: LEG_B, length: 0.22449210617683604, volume: 0.24422991566799818,
  height: 0.4558414077291458}
- {id: 2, label: BODY, length: 0.03187857154961012, volume: 0.0461606746560142, height: 0.7488584474885847}
- {id: 3, label: LOWBODY, length: 0.05119232678871387, volume: 0.08799378606302706,
  height: 0.6497716894977169}
- {id: 4, label: HEAD, length: 0.07682568422635339, volume: 0.1250554815801154, height: 0.9031963470319636}
- {id: 5, label: LOWBODY, length: 0.047526801269541924, volume: 0.04715934309809143,
  height: 0.6727549467275494}
- {id: 6, label: LEG_A, length: 0.2539111105967155, volume: 0.24900133155792273, height: 0.263285728164772}
- {id: 7, label: ARM_A, length: 0.14582994809281, volume: 0.09531735463826009, height: 0.7026255707762556}
edges:
- [0, 2]
- [0, 4]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
