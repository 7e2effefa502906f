id: syn-1039
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.22137718513411042, volume: 0.11016645784857705,
  height: 0.7130476649013}
- {id: 1, label: LOWARM_A, length: 0.0954253732538237, volume: 0.20789332378736353,
  height: 0.6492537313432836}
- {id: 2, label: LEG_B, length: 0.2994409914861887, volume: 0.2604259889028101, height: 0.2672005824535857}
- {id: 3, label: HEAD_UPARM, length: 0.10449813940626307, volume: 0.1992124574906032,
  height: 0.880597014925373}
- {id: 4, label: LEG_A, length: 0.2792583107196141, volume: 0.22230177197064616, height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
