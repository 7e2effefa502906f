id: syn-1013
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.024063261123397045, volume: 0.0008160304651373653,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.0235547336136122, volume: 0.0009973705685012242,
  height: 0.5743243243243243}
- {id: 2, label: UNLABELED, length: 0.02574032233044572, volume: 0.0011787106718650832,
  height: 0.6013513513513513}
- {id: 3, label: UNLABELED, length: 0.01441560576778067, volume: 0.0011787106718650832,
  height: 0.608108108108108}
- {id: 4, label: ARM_A, length: 0.1770554892916473, volume: 0.10943875238008886, height: 0.7545945945945944}
- {id: 5, label: LEG_B, length: 0.24949299099508548, volume: 0.23701151509656362,
  height: 0.451398767188241}
- {id: 6, label: BODY_ARM, length: 0.09235309445574333, volume: 0.1987487532867894,
  height: 0.6885885885885886}
- {id: 7, label: HEAD_UPARM, length: 0.10139982897607105, volume: 0.1772599510381721,
  height: 0.891891891891892}
- {id: 8, label: LEG_A, length: 0.2919246734462172, volume: 0.27337020582101734, height: 0.28448448448448443}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
