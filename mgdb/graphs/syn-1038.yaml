id: syn-1038
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02437729877668875, volume: 0.0010764262648008613,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.023862134727284892, volume: 0.000986724076067456,
  height: 0.5743243243243243}
- {id: 2, label: ARM_A, length: 0.1900568296477672, volume: 0.11123071402942232, height: 0.7432432432432433}
- {id: 3, label: LEG_B, length: 0.26477446069252975, volume: 0.2357373519913886, height: 0.41453615777940106}
- {id: 4, label: LOWARM_A, length: 0.10715137121020636, volume: 0.22021887334050952,
  height: 0.6756756756756757}
- {id: 5, label: HEAD_UPARM, length: 0.10715137121020647, volume: 0.1812881234302117,
  height: 0.891891891891892}
- {id: 6, label: LEG_A, length: 0.2826265337353167, volume: 0.24946178686759957, height: 0.27764127764127755}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
