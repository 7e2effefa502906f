id: syn-0136
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17327119597493226, volume: 0.09448067440750756,
  height: 0.5911495911495912}
- {id: 1, label: BODY, length: 0.0836510768480143, volume: 0.21043422936217593, height: 0.5267857142857143}
- {id: 2, label: LEG_B, length: 0.2432326380744684, volume: 0.23826944488627325, height: 0.20984278879015716}
- {id: 3, label: HEAD, length: 0.0801354112224032, volume: 0.11197709559408303, height: 0.7459415584415584}
- {id: 4, label: LEG_A, length: 0.23917350859645273, volume: 0.24192778749801178,
  height: 0.21737786023500305}
- {id: 5, label: ARM_A, length: 0.18053616928372895, volume: 0.10291076825194846,
  height: 0.8125541125541125}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
