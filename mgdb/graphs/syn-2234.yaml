id: syn-2234
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1833437790302165, volume: 0.10907168215121989, height: 0.7393162393162391}
- {id: 1, label: LEG_B, length: 0.23250082412382353, volume: 0.2438250623158849, height: 0.40364265364265367}
- {id: 2, label: BODY, length: 0.07107008274301066, volume: 0.17304932396706701, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.08553792878512151, volume: 0.12833295566130373, height: 0.8903133903133903}
- {id: 4, label: ARM_A, length: 0.15410673083826576, volume: 0.10431301457814036,
  height: 0.7641941391941391}
- {id: 5, label: LEG_A, length: 0.2252834022511201, volume: 0.23763124103028932, height: 0.2701400254591743}
- {id: 6, label: UNLABELED, length: 0.018528639369102377, volume: 0.0015106881184379487,
  height: 0.6217948717948718}
- {id: 7, label: UNLABELED, length: 0.029628612859339484, volume: 0.002266032177656923,
  height: 0.6089743589743588}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
