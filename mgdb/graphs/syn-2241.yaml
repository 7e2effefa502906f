id: syn-2241
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.018906862760462724, volume: 0.0008491585610622202,
  height: 0.836986301369863}
- {id: 1, label: UNLABELED, length: 0.01666690618219708, volume: 0.0004631773969430292,
  height: 0.8438356164383561}
- {id: 2, label: ARM_B, length: 0.15732918318868372, volume: 0.1109309865678555, height: 0.8550513698630136}
- {id: 3, label: UNLABELED, length: 0.0176980938313786, volume: 0.00038598116411919103,
  height: 0.8575342465753425}
- {id: 4, label: LEG_B, length: 0.21163737588589512, volume: 0.22379187895630695,
  height: 0.28767123287671226}
- {id: 5, label: BODY, length: 0.07060560399973831, volume: 0.1804847923421337, height: 0.6721461187214612}
- {id: 6, label: LEG_A, length: 0.21830840169186394, volume: 0.24602439400957235,
  height: 0.2842465753424658}
- {id: 7, label: HEAD, length: 0.07550707623115098, volume: 0.1289177088158098, height: 0.896404109589041}
- {id: 8, label: ARM_A, length: 0.16006863345459119, volume: 0.10668519376254439,
  height: 0.8541952054794522}
- {id: 9, label: UNLABELED, length: 0.017698093831378603, volume: 0.00038598116411919103,
  height: 0.8575342465753425}
- {id: 10, label: UNLABELED, length: 0.01666690618219708, volume: 0.00038598116411919103,
  height: 0.8438356164383561}
- {id: 11, label: UNLABELED, length: 0.018906862760462727, volume: 0.0006947660954145438,
  height: 0.836986301369863}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 7]
- [2, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [8, 11]
- [9, 10]
- [9, 11]
- [10, 11]
