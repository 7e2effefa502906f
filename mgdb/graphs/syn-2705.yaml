id: syn-2705
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.29654831099150725, volume: 0.25201784197111304,
  height: 0.29638028050726467}
- {id: 1, label: BODY_ARM, length: 0.09567810726860068, volume: 0.21707731520815635,
  height: 0.7032195594287097}
- {id: 2, label: HEAD_UPARM, length: 0.09326972140525311, volume: 0.17767629566694987,
  height: 0.9012345679012346}
- {id: 3, label: LEG_A, length: 0.3043099797714071, volume: 0.2558411214953271, height: 0.2816555872111427}
- {id: 4, label: ARM_A, length: 0.2101938805632318, volume: 0.09738742565845371, height: 0.8550174105729661}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
