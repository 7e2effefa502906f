id: syn-3052
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02562680280415923, volume: 0.0031998809346628966,
  height: 0.5726907630522088}
- {id: 1, label: ARM_B, length: 0.1352184426755691, volume: 0.10284268492335169, height: 0.73285140562249}
- {id: 2, label: LEG_B, length: 0.04603805551387526, volume: 0.010269385325197201,
  height: 0.5853413654618475}
- {id: 3, label: LEG_A, length: 0.14368057914637086, volume: 0.08267599345140646,
  height: 0.4113003739094308}
- {id: 4, label: LEG_B, length: 0.06695447749517822, volume: 0.11616311951183213,
  height: 0.5665739882607352}
- {id: 5, label: BODY, length: 0.0781988139409025, volume: 0.16862628367316565, height: 0.6930220883534137}
- {id: 6, label: LEG_A, length: 0.26673277978563303, volume: 0.2946867093317458, height: 0.28471026965002866}
- {id: 7, label: HEAD, length: 0.07893237606225173, volume: 0.12241404970977823, height: 0.9029057406094968}
- {id: 8, label: ARM_A, length: 0.15861767257606002, volume: 0.09912189313885995,
  height: 0.7197823552273611}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
