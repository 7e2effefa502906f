id: syn-1811
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.26987696725054444, volume: 0.10240963855421688,
  height: 0.8313725490196079}
- {id: 1, label: BODY_LEGS, length: 0.40920332715670826, volume: 0.6781814759036144,
  height: 0.34211017740429506}
- {id: 2, label: HEAD, length: 0.10432194192834315, volume: 0.11558734939759036, height: 0.8169117647058823}
- {id: 3, label: ARM_A, length: 0.21659776366440409, volume: 0.10382153614457833,
  height: 0.6827886710239652}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
