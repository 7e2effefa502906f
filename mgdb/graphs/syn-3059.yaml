id: syn-3059
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.15470809072834024, volume: 0.0997478493028775, height: 0.6865736704446382}
- {id: 1, label: BODY, length: 0.028273523429330344, volume: 0.03730347078018392,
  height: 0.7252252252252254}
- {id: 2, label: LOWBODY, length: 0.05609236306384199, volume: 0.12696529219816077,
  height: 0.6141141141141142}
- {id: 3, label: LEG_B, length: 0.2532519142152873, volume: 0.2677988727380599, height: 0.26537406972189576}
- {id: 4, label: HEAD, length: 0.07661423496633994, volume: 0.12273805992287155, height: 0.8910969793322733}
- {id: 5, label: LOWBODY, length: 0.05560642969312093, volume: 0.038193414417086916,
  height: 0.6801801801801801}
- {id: 6, label: ARM_A, length: 0.06799742816000773, volume: 0.08053989913972115,
  height: 0.7619542619542619}
- {id: 7, label: LEG_A, length: 0.21574962313168475, volume: 0.2118065855829131, height: 0.260851760851761}
- {id: 8, label: LOWARM_A, length: 0.0917063926120467, volume: 0.014906555918125187,
  height: 0.5860597439544808}
edges:
- [0, 1]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 7]
- [4, 6]
- [5, 6]
- [5, 8]
- [6, 8]
