id: syn-3546
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.031206278959104876, volume: 0.002556610664718773,
  height: 0.7900665642601128}
- {id: 1, label: ARM_B, length: 0.16974537144371318, volume: 0.10622108595081568,
  height: 0.7433474530248724}
- {id: 2, label: UNLABELED, length: 0.02083613618933115, volume: 0.00103481860238617,
  height: 0.7885304659498208}
- {id: 3, label: LEG_B, length: 0.23942714269037782, volume: 0.2422084246408571, height: 0.2182163187855787}
- {id: 4, label: LOWBODY, length: 0.07118730420348762, volume: 0.17798879961042124,
  height: 0.5698924731182795}
- {id: 5, label: BODY, length: 0.01765456555861338, volume: 0.025383491599707816,
  height: 0.6720430107526882}
- {id: 6, label: LEG_A, length: 0.21958686638635364, volume: 0.24026053080107138,
  height: 0.24263674614305755}
- {id: 7, label: HEAD, length: 0.08430646570142133, volume: 0.12180423666910153, height: 0.7795698924731183}
- {id: 8, label: ARM_A, length: 0.1460498688675972, volume: 0.08254200146092039, height: 0.8440860215053765}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
