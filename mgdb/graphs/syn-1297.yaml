id: syn-1297
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19684423101082416, volume: 0.1006362810024672, height: 0.8042474607571559}
- {id: 1, label: LEG_B, length: 0.21486683385232297, volume: 0.2668484612388002, height: 0.25459991442019686}
- {id: 2, label: LOWBODY, length: 0.053404546991502266, volume: 0.15686274509803924,
  height: 0.6052631578947368}
- {id: 3, label: BODY, length: 0.011934313717929213, volume: 0.013374886378392417,
  height: 0.7192982456140351}
- {id: 4, label: HEAD, length: 0.11761281830198442, volume: 0.11660823269705232, height: 0.9064327485380118}
- {id: 5, label: LEG_A, length: 0.22042733883254212, volume: 0.2652902220490846, height: 0.25856307435254805}
- {id: 6, label: ARM_A, length: 0.1849099172928949, volume: 0.08037917153616413, height: 0.8099415204678362}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
