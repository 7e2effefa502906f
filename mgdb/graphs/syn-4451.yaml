id: syn-4451
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 90
nodes:
- {id: 0, label: LOWARM_A, length: 0.0625492407695567, volume: 0.02428309945088469,
  height: 0.46666666666666673}
- {id: 1, label: ARM_B, length: 0.10475218731255571, volume: 0.10250152532031727,
  height: 0.6539215686274511}
- {id: 2, label: LEG_A, length: 0.04940017959666673, volume: 0.024039048200122027,
  height: 0.5125000000000001}
- {id: 3, label: LEG_B, length: 0.15960938961765544, volume: 0.09847467968273338,
  height: 0.17756410256410252}
- {id: 4, label: LEG_A, length: 0.03924327312083482, volume: 0.038926174496644296,
  height: 0.4238095238095238}
- {id: 5, label: LEG_B, length: 0.04767605829098027, volume: 0.08346552776082979,
  height: 0.5166666666666667}
- {id: 6, label: BODY, length: 0.03497295763313758, volume: 0.05954850518608908, height: 0.6111111111111112}
- {id: 7, label: HEAD_BODY_UPARMS, length: 0.13649094013142302, volume: 0.24392922513727885,
  height: 0.8365079365079364}
- {id: 8, label: LEG_A, length: 0.05286451124758785, volume: 0.08956680902989629,
  height: 0.5083333333333333}
- {id: 9, label: ARM_A, length: 0.13447826949290048, volume: 0.10115924344112263,
  height: 0.5888888888888889}
- {id: 10, label: LEG_B, length: 0.17796299278670125, volume: 0.13410616229408176,
  height: 0.22559523809523804}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [1, 7]
- [1, 9]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
- [8, 10]
- [9, 10]
