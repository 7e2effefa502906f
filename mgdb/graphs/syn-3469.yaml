id: syn-3469
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.265171742740616, volume: 0.2221540349800552, height: 0.39414802065404475}
- {id: 1, label: HEAD_UPARM, length: 0.11514683631362048, volume: 0.19889536667689472,
  height: 0.8853413654618474}
- {id: 2, label: BODY_ARM, length: 0.09570431512925762, volume: 0.2042957962565204,
  height: 0.6631230805575241}
- {id: 3, label: LEG_A, length: 0.2903268549418957, volume: 0.2589751457502301, height: 0.2720111214087117}
- {id: 4, label: ARM_A, length: 0.23365025087461036, volume: 0.11567965633629948,
  height: 0.8438755020080322}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
