id: syn-0576
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1671970041984304, volume: 0.10160197828190518, height: 0.5187793427230046}
- {id: 1, label: LOWBODY, length: 0.07289710609653091, volume: 0.157832491129986,
  height: 0.46551101480678947}
- {id: 2, label: BODY, length: 0.020746926784334933, volume: 0.02515858509837652,
  height: 0.5833333333333333}
- {id: 3, label: HEAD, length: 0.09350042015571526, volume: 0.11127835716589612, height: 0.7042253521126761}
- {id: 4, label: LEG_B, length: 0.2231326994622561, volume: 0.2595419847328244, height: 0.2034428794992176}
- {id: 5, label: ARM_A, length: 0.1937784161641, volume: 0.08214170519299, height: 0.8089201877934271}
- {id: 6, label: LEG_A, length: 0.2287474271386323, volume: 0.2624448983980217, height: 0.21126760563380287}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
