id: syn-1008
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17447413551146673, volume: 0.09996579442449119,
  height: 0.5392156862745098}
- {id: 1, label: BODY, length: 0.08228021283032665, volume: 0.15631948007525226, height: 0.4852941176470588}
- {id: 2, label: LEG_B, length: 0.2232007083934846, volume: 0.22182315717461948, height: 0.19453781512605048}
- {id: 3, label: UNLABELED, length: 0.013516820337885491, volume: 0.0062425175303574484,
  height: 0.6029411764705882}
- {id: 4, label: HEAD, length: 0.0897376083798869, volume: 0.11698306824012315, height: 0.7205882352941178}
- {id: 5, label: ARM_A, length: 0.16839846341454415, volume: 0.09560458354711819,
  height: 0.8088235294117647}
- {id: 6, label: LEG_A, length: 0.24839205113240542, volume: 0.30306139900803836,
  height: 0.21266968325791857}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
