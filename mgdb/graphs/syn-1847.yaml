id: syn-1847
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.26297650437237896, volume: 0.11644612476370511,
  height: 0.6090548578982153}
- {id: 1, label: HEAD, length: 0.10124351124334949, volume: 0.11266540642722117, height: 0.7696629213483145}
- {id: 2, label: BODY_LEGS, length: 0.4001695408207656, volume: 0.6745746691871456,
  height: 0.3209496194273287}
- {id: 3, label: BODY, length: 0.02148676103740769, volume: 0.016824196597353496,
  height: 0.6797752808988764}
- {id: 4, label: ARM_A, length: 0.21412368252609823, volume: 0.07948960302457468,
  height: 0.848314606741573}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
