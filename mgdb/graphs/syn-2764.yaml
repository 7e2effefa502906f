id: syn-2764
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17264511208962252, volume: 0.10113207547169811,
  height: 0.8256259204712811}
- {id: 1, label: LEG_B, length: 0.24291054827577832, volume: 0.2608086253369272, height: 0.23519693365054184}
- {id: 2, label: BODY, length: 0.0670286038667059, volume: 0.1681940700808625, height: 0.5775486827033219}
- {id: 3, label: HEAD, length: 0.07510173170917378, volume: 0.11708894878706198, height: 0.7519708914493632}
- {id: 4, label: ARM_A, length: 0.15802146879024706, volume: 0.09994609164420486,
  height: 0.6410162002945509}
- {id: 5, label: LEG_A, length: 0.23671492097404898, volume: 0.25067385444743934,
  height: 0.24749281155761274}
- {id: 6, label: UNLABELED, length: 0.02572734310748333, volume: 0.0012938005390835579,
  height: 0.5402061855670104}
- {id: 7, label: UNLABELED, length: 0.021850271186940284, volume: 0.0008625336927223719,
  height: 0.5283505154639175}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
