id: syn-0582
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.18890421643402575, volume: 0.10911758068156173,
  height: 0.7616438356164383}
- {id: 1, label: LEG_B, length: 0.2860046032172932, volume: 0.25321597833446174, height: 0.45353881278538805}
- {id: 2, label: BODY_ARM, length: 0.09540304902812155, volume: 0.20661250282103363,
  height: 0.6843226788432267}
- {id: 3, label: HEAD_UPARM, length: 0.11050416107387033, volume: 0.179304897314376,
  height: 0.8904109589041096}
- {id: 4, label: LEG_A, length: 0.31918397024668926, volume: 0.2517490408485669, height: 0.26900933095096274}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
