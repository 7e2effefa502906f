id: syn-0580
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.22399383323594066, volume: 0.11081111486106425,
  height: 0.7243923611111112}
- {id: 1, label: LEG_B, length: 0.2839232302113094, volume: 0.23917201034987062, height: 0.27789069557362245}
- {id: 2, label: BODY_ARM, length: 0.09974806663825346, volume: 0.24265946675666558,
  height: 0.6730324074074074}
- {id: 3, label: HEAD_UPARM, length: 0.10390078758629569, volume: 0.17437282033974574,
  height: 0.888888888888889}
- {id: 4, label: LEG_A, length: 0.28843408232820084, volume: 0.23298458769265384,
  height: 0.260837542087542}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
