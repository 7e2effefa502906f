id: syn-3226
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l+lunge_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
  left_arm_pose: lunge_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19161411598166359, volume: 0.10107724043089618,
  height: 0.9044001266223487}
- {id: 1, label: LEG_B, length: 0.22754087582886473, volume: 0.23462449384979753,
  height: 0.27195517030032396}
- {id: 2, label: BODY, length: 0.07516012032356181, volume: 0.2026128810451524, height: 0.6730681298582534}
- {id: 3, label: HEAD, length: 0.07383287214258853, volume: 0.1150584460233784, height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.23674889211895447, volume: 0.24600809840323937,
  height: 0.26724279835390946}
- {id: 5, label: ARM_A, length: 0.1501158336452661, volume: 0.09710443884177554, height: 0.8713659896455594}
- {id: 6, label: UNLABELED, length: 0.0184651300156577, volume: 0.000993200397280159,
  height: 0.9135802469135803}
- {id: 7, label: UNLABELED, length: 0.026522159943443185, volume: 0.0025212010084804033,
  height: 0.9197530864197532}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
