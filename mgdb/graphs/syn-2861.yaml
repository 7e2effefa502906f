id: syn-2861
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18764602926880283, volume: 0.10022993311036789,
  height: 0.6280864197530865}
- {id: 1, label: BODY, length: 0.0733355389043556, volume: 0.1783026755852843, height: 0.46961591220850485}
- {id: 2, label: HEAD, length: 0.08385494325536583, volume: 0.1159071906354515, height: 0.6784676833696444}
- {id: 3, label: LEG_B, length: 0.21760338216526237, volume: 0.24916387959866218,
  height: 0.18994055784179242}
- {id: 4, label: ARM_A, length: 0.17380046121279685, volume: 0.09322742474916387,
  height: 0.7829520697167757}
- {id: 5, label: LEG_A, length: 0.22925412162110023, volume: 0.2620192307692308, height: 0.19305779209160848}
- {id: 6, label: UNLABELED, length: 0.034505523572316454, volume: 0.0011496655518394648,
  height: 0.9894179894179894}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 6]
