id: syn-3853
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 360
nodes:
- {id: 0, label: BODY, length: 0.1095384183302673, volume: 0.28040037873664275, height: 0.6739969135802469}
- {id: 1, label: LEG_A, length: 0.23222453093659576, volume: 0.18111727309617204,
  height: 0.2588383838383838}
- {id: 2, label: LEG_B, length: 0.17699495155746575, volume: 0.19329095089949952,
  height: 0.4106481481481482}
- {id: 3, label: ARM_A, length: 0.19843808940307806, volume: 0.11199783579061275,
  height: 0.7927517361111112}
- {id: 4, label: ARM_B, length: 0.18520099676564097, volume: 0.11551467604490735,
  height: 0.7583812260536398}
- {id: 5, label: HEAD, length: 0.09760301300695219, volume: 0.11767888543216556, height: 0.9023148148148149}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
