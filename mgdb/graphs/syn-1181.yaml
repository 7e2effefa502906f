id: syn-1181
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_A, length: 0.25229771313134197, volume: 0.21527906545521974,
  height: 0.4635814889336017}
- {id: 1, label: BODY_LEGS, length: 0.3388873275664142, volume: 0.3547190802892639,
  height: 0.3104340327680368}
- {id: 2, label: ARM_B, length: 0.06469750996373812, volume: 0.11959948080845541,
  height: 0.6971830985915494}
- {id: 3, label: HEAD_UPARM, length: 0.12426176067823483, volume: 0.20072315965139997,
  height: 0.8802816901408451}
- {id: 4, label: ARM_A, length: 0.21985568866027097, volume: 0.10967921379566106,
  height: 0.8484701311316174}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
