id: syn-2672
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16032947721090623, volume: 0.10452124882531065,
  height: 0.7083333333333334}
- {id: 1, label: LEG_B, length: 0.2406232353916498, volume: 0.2343113709930041, height: 0.26460017969451927}
- {id: 2, label: BODY, length: 0.08238497352140399, volume: 0.21290592043437406, height: 0.6785714285714285}
- {id: 3, label: UNLABELED, length: 0.01221665874804272, volume: 0.006891510911558944,
  height: 0.7976190476190477}
- {id: 4, label: HEAD, length: 0.07177666840971397, volume: 0.10452124882531065, height: 0.9047619047619048}
- {id: 5, label: LEG_A, length: 0.24195563917018853, volume: 0.25154014827190146,
  height: 0.27532467532467525}
- {id: 6, label: ARM_A, length: 0.14611704327220484, volume: 0.0824892972747207, height: 0.7210317460317461}
- {id: 7, label: UNLABELED, length: 0.01647378839498274, volume: 0.0008353346559465387,
  height: 0.5416666666666666}
- {id: 8, label: UNLABELED, length: 0.02812251588090731, volume: 0.0019839198078730295,
  height: 0.5238095238095238}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
