id: syn-2223
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
nodes:
- {id: 0, label: LEG_B, length: 0.25000530409979516, volume: 0.21561119293078054,
  height: 0.2673572228443448}
- {id: 1, label: BODY, length: 0.07775650098201935, volume: 0.1779823269513991, height: 0.6644736842105263}
- {id: 2, label: ARM_B, length: 0.13315849521774908, volume: 0.11627393225331369,
  height: 0.7177033492822966}
- {id: 3, label: LEG_A, length: 0.253933917980153, volume: 0.258321060382916, height: 0.2891812865497076}
- {id: 4, label: UNLABELED, length: 0.012353374776867326, volume: 0.006480117820324005,
  height: 0.7763157894736842}
- {id: 5, label: HEAD, length: 0.0853213671831926, volume: 0.13343151693667155, height: 0.894736842105263}
- {id: 6, label: ARM_A, length: 0.14209669139242298, volume: 0.08829160530191457,
  height: 0.7036842105263157}
- {id: 7, label: UNLABELED, length: 0.01991824097804058, volume: 0.0007363770250368188,
  height: 0.5328947368421052}
- {id: 8, label: UNLABELED, length: 0.025456107389759928, volume: 0.0028718703976435933,
  height: 0.5197368421052632}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
