id: syn-2523
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18184327568025624, volume: 0.10401446109813964,
  height: 0.9028822055137846}
- {id: 1, label: LEG_B, length: 0.24012913705662875, volume: 0.24320253069217443,
  height: 0.2825956937799043}
- {id: 2, label: BODY, length: 0.07634625761526988, volume: 0.17112299465240643, height: 0.6641995614035089}
- {id: 3, label: UNLABELED, length: 0.014460692712959917, volume: 0.008812231678843112,
  height: 0.7880116959064326}
- {id: 4, label: HEAD, length: 0.07721977888434979, volume: 0.12050915116366649, height: 0.9013157894736841}
- {id: 5, label: LEG_A, length: 0.22930527209450308, volume: 0.19409505159298032,
  height: 0.25467836257309934}
- {id: 6, label: ARM_A, length: 0.18069558595603236, volume: 0.15824357912178957,
  height: 0.7256191950464396}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
