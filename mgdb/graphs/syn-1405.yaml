id: syn-1405
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.229850441728623, volume: 0.2391304347826087, height: 0.3455992509363296}
- {id: 1, label: ARM_B, length: 0.1781252577249885, volume: 0.0976235484742101, height: 0.8336353751359188}
- {id: 2, label: BODY, length: 0.0801575375055806, volume: 0.20307858493113692, height: 0.595725930821767}
- {id: 3, label: LEG_A, length: 0.25283872870485685, volume: 0.25857412908452604,
  height: 0.22254681647940075}
- {id: 4, label: HEAD, length: 0.0809027766109625, volume: 0.1089657034836619, height: 0.7914325842696629}
- {id: 5, label: ARM_A, length: 0.17812525772498847, volume: 0.09262759924385633,
  height: 0.8336353751359188}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
