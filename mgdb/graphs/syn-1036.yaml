id: syn-1036
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.024051030512742638, volume: 0.0008188517878264035,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.02354276147174751, volume: 0.0010008188517878264,
  height: 0.5743243243243243}
- {id: 2, label: UNLABELED, length: 0.025727239321499912, volume: 0.0011827859157492494,
  height: 0.6013513513513513}
- {id: 3, label: UNLABELED, length: 0.014408278761661715, volume: 0.0011827859157492494,
  height: 0.608108108108108}
- {id: 4, label: ARM_A, length: 0.17696549746790208, volume: 0.11245564552815941,
  height: 0.7545945945945944}
- {id: 5, label: LEG_B, length: 0.24936618143181738, volume: 0.23755800200163774,
  height: 0.451398767188241}
- {id: 6, label: LOWARM_A, length: 0.0884454675784816, volume: 0.187335092348285,
  height: 0.6885885885885886}
- {id: 7, label: HEAD_UPARM, length: 0.10571724628174518, volume: 0.18387771813301793,
  height: 0.891891891891892}
- {id: 8, label: LEG_A, length: 0.29177629717240183, volume: 0.27458829951778735,
  height: 0.28448448448448443}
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
