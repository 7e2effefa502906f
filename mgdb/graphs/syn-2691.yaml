id: syn-2691
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1950034223572632, volume: 0.09891526151863388, height: 0.8064024390243903}
- {id: 1, label: LEG_B, length: 0.25052606585652737, volume: 0.2586188379336269, height: 0.2706703482129161}
- {id: 2, label: BODY, length: 0.07754765890901365, volume: 0.1904199334120932, height: 0.6953610712577715}
- {id: 3, label: HEAD, length: 0.06946952893688563, volume: 0.11051444527977661, height: 0.9077743902439025}
- {id: 4, label: LEG_A, length: 0.21807515505315186, volume: 0.2444420577811191, height: 0.45857118145649534}
- {id: 5, label: ARM_A, length: 0.18937816888715836, volume: 0.0970894640747503, height: 0.8060975609756097}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
