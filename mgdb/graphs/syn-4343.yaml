id: syn-4343
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.18654329109511042, volume: 0.0984940984940985, height: 0.8567153011597455}
- {id: 1, label: LEG_B, length: 0.23788893632857924, volume: 0.24311490978157646,
  height: 0.24875229839768834}
- {id: 2, label: HEAD, length: 0.07785044082318801, volume: 0.11979378646045313, height: 0.8449074074074073}
- {id: 3, label: BODY, length: 0.08092179224719459, volume: 0.20553520553520555, height: 0.6303558460421204}
- {id: 4, label: LEG_A, length: 0.2504824563590464, volume: 0.2511192511192511, height: 0.24434156378600821}
- {id: 5, label: ARM_A, length: 0.16631308314688137, volume: 0.08194274860941529,
  height: 0.8117283950617284}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
