id: syn-2265
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.2926585984522411, volume: 0.24900538263515093, height: 0.2701400254591743}
- {id: 1, label: BODY_ARM, length: 0.09882490408988362, volume: 0.19806537171386224,
  height: 0.6725427350427351}
- {id: 2, label: HEAD_UPARM, length: 0.11590593570336118, volume: 0.19377486543412123,
  height: 0.8846153846153845}
- {id: 3, label: LEG_A, length: 0.265622261167238, volume: 0.24471487635540992, height: 0.4680555555555555}
- {id: 4, label: ARM_A, length: 0.22698830058727607, volume: 0.11443950386145564,
  height: 0.8423831070889894}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
