id: syn-2677
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18335769653075704, volume: 0.09070981210855951,
  height: 0.6910569105691059}
- {id: 1, label: BODY, length: 0.08733624472432427, volume: 0.21064718162839247, height: 0.6897018970189702}
- {id: 2, label: HEAD, length: 0.077239595127713, volume: 0.11064718162839249, height: 0.9077743902439025}
- {id: 3, label: LEG_B, length: 0.23731680439183345, volume: 0.25365344467640916,
  height: 0.4124661246612466}
- {id: 4, label: LEG_A, length: 0.2526274036019127, volume: 0.23392484342379957, height: 0.27059364933271973}
- {id: 5, label: ARM_A, length: 0.1621222556234594, volume: 0.10041753653444677, height: 0.7154471544715447}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
