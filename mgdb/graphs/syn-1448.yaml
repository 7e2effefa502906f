id: syn-1448
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.22806390986310923, volume: 0.24388596135657345,
  height: 0.39497863247863246}
- {id: 1, label: ARM_B, length: 0.18195622758095634, volume: 0.09282529387920552,
  height: 0.8548387096774193}
- {id: 2, label: BODY, length: 0.07307865648285622, volume: 0.19578435346574785, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.08766212516689027, volume: 0.11403864342656397, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.2508735184478301, volume: 0.26199162275368193, height: 0.25393162393162394}
- {id: 5, label: ARM_A, length: 0.1783655624583578, volume: 0.09147412511822726, height: 0.8548387096774193}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
