id: syn-3079
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01779093840063556, volume: 0.0012173780719774785,
  height: 0.47938144329896903}
- {id: 1, label: UNLABELED, length: 0.032350089220118776, volume: 0.0028912729209465116,
  height: 0.4639175257731959}
- {id: 2, label: ARM_B, length: 0.16126247693609613, volume: 0.10142281062162369,
  height: 0.6242101762554043}
- {id: 3, label: BODY, length: 0.08011001034204522, volume: 0.1884653427680134, height: 0.5824742268041236}
- {id: 4, label: UNLABELED, length: 0.011034012990279236, volume: 0.004945598417408506,
  height: 0.6804123711340206}
- {id: 5, label: HEAD, length: 0.07677949142928732, volume: 0.11572700296735905, height: 0.7680412371134021}
- {id: 6, label: ARM_A, length: 0.1605798888551521, volume: 0.0991402267366659, height: 0.8405283505154639}
- {id: 7, label: LEG_B, length: 0.21424605430511043, volume: 0.23503005402115196,
  height: 0.353460972017673}
- {id: 8, label: LEG_A, length: 0.24584703752127532, volume: 0.2511603134748535, height: 0.22933281462750435}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
