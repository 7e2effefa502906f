id: syn-1488
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1877336952160712, volume: 0.12591605596269154, height: 0.8917483660130718}
- {id: 1, label: LEG_B, length: 0.237669788778325, volume: 0.22904730179880078, height: 0.24415784832451498}
- {id: 2, label: BODY, length: 0.07996931750043708, volume: 0.2043970686209194, height: 0.6252723311546842}
- {id: 3, label: HEAD, length: 0.07410611356815909, volume: 0.08527648234510327, height: 0.8601851851851852}
- {id: 4, label: LEG_A, length: 0.2327873897209365, volume: 0.24157228514323786, height: 0.2816708754208755}
- {id: 5, label: ARM_A, length: 0.1877336952160712, volume: 0.11379080612924718, height: 0.8917483660130718}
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
