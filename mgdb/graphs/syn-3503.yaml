id: syn-3503
topology: BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
nodes:
- {id: 0, label: BODY, length: 0.06436440864964811, volume: 0.045381069268993594,
  height: 0.7502738225629791}
- {id: 1, label: LEG_B, length: 0.21397521431030622, volume: 0.1533856193498174, height: 0.7158634538152611}
- {id: 2, label: UNLABELED, length: 0.017176539843169004, volume: 0.0064659043285637315,
  height: 0.783132530120482}
- {id: 3, label: LOWBODY, length: 0.07591907370418786, volume: 0.10513081482368437,
  height: 0.6686746987951807}
- {id: 4, label: HEAD, length: 0.09524756294230478, volume: 0.12093635873795128, height: 0.8909321496512366}
- {id: 5, label: BODY_LEGS, length: 0.23780103774726058, volume: 0.3660420283781357,
  height: 0.2556106780061422}
- {id: 6, label: UNLABELED, length: 0.017176539843169004, volume: 0.007902771957133448,
  height: 0.783132530120482}
- {id: 7, label: LEG_A, length: 0.21397521431030628, volume: 0.1524277075974376, height: 0.7158634538152612}
- {id: 8, label: LOWBODY, length: 0.06436440864964812, volume: 0.042327725558282944,
  height: 0.7502738225629791}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
