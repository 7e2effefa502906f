id: syn-3470
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: LEG_B, length: 0.29341752478763905, volume: 0.2477805669503459, height: 0.2565925925925926}
- {id: 1, label: BODY_ARM, length: 0.11173351238159618, volume: 0.23951509214473762,
  height: 0.640233918128655}
- {id: 2, label: HEAD_UPARM, length: 0.10400422946440908, volume: 0.17069736117063614,
  height: 0.8861728395061728}
- {id: 3, label: LEG_A, length: 0.2815327920609563, volume: 0.24043347823424968, height: 0.2763888888888889}
- {id: 4, label: ARM_A, length: 0.2093119413053993, volume: 0.10157350150003061, height: 0.8278062678062676}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
