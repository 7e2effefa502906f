id: syn-3983
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4260
nodes:
- {id: 0, label: BODY_LEGS, length: 0.09067832728301796, volume: 0.1848480963978977,
  height: 0.5200501253132832}
- {id: 1, label: LEG_A, length: 0.23313195370924228, volume: 0.1457505448019485, height: 0.18552631578947368}
- {id: 2, label: BODY_ARM, length: 0.10990386322502489, volume: 0.25689014228945006,
  height: 0.7231682146542827}
- {id: 3, label: ARM_A, length: 0.18190517259784017, volume: 0.08473272657351623,
  height: 0.7754083484573503}
- {id: 4, label: UNLABELED, length: 0.030533637053692855, volume: 0.001025509550057685,
  height: 0.5657894736842106}
- {id: 5, label: LOWARM_A, length: 0.0539629208061458, volume: 0.052941930521727985,
  height: 0.591130604288499}
- {id: 6, label: LEG_B, length: 0.21100285684964612, volume: 0.1362645814639149, height: 0.20128022759601705}
- {id: 7, label: HEAD_UPARM, length: 0.08888126847538973, volume: 0.137546468401487,
  height: 0.9144736842105261}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 7]
- [4, 5]
