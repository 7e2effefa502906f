id: syn-2704
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.1908929802815107, volume: 0.1043238075002656, height: 0.7350386100386102}
- {id: 1, label: LEG_B, length: 0.31270101711273746, volume: 0.24168702857749924,
  height: 0.2652761457109283}
- {id: 2, label: BODY_ARM, length: 0.09607683264500533, volume: 0.22150217783915863,
  height: 0.6486486486486487}
- {id: 3, label: HEAD_UPARM, length: 0.10917602375069227, volume: 0.17730797832784448,
  height: 0.8783783783783784}
- {id: 4, label: LEG_A, length: 0.2911531462100542, volume: 0.25517900775523217, height: 0.28378378378378394}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
