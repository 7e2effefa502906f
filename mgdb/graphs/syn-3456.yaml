id: syn-3456
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15963824494660067, volume: 0.11211034818010573,
  height: 0.6017361111111112}
- {id: 1, label: BODY, length: 0.07634556098385567, volume: 0.17463693261226226, height: 0.5464409722222223}
- {id: 2, label: UNLABELED, length: 0.014189452364023138, volume: 0.00686637904842924,
  height: 0.6377314814814815}
- {id: 3, label: HEAD, length: 0.08811864274802753, volume: 0.1257823418606064, height: 0.7393790849673203}
- {id: 4, label: LEG_B, length: 0.22315312975450224, volume: 0.23515829130461202,
  height: 0.2299382716049383}
- {id: 5, label: ARM_A, length: 0.19010634610568056, volume: 0.10129428206842073,
  height: 0.8280228758169934}
- {id: 6, label: LEG_A, length: 0.2484486230973101, volume: 0.2441514249255636, height: 0.2112608932461873}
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
