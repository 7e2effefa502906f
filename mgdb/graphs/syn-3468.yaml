id: syn-3468
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11720047846457649, volume: 0.20361145703611458,
  height: 0.8853413654618474}
- {id: 1, label: LEG_B, length: 0.30648390216189214, volume: 0.2660647571606476, height: 0.2725517454433117}
- {id: 2, label: BODY_ARM, length: 0.08762726716961848, volume: 0.176027397260274,
  height: 0.6746987951807228}
- {id: 3, label: ARM_A, length: 0.237817399700746, volume: 0.11774595267745953, height: 0.8438755020080322}
- {id: 4, label: LEG_A, length: 0.25087095250316693, volume: 0.2365504358655044, height: 0.4576400841461082}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
