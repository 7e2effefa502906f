id: syn-3676
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.25422867653617665, volume: 0.11472848840842342,
  height: 0.8238351254480286}
- {id: 1, label: LEG_B, length: 0.2431084809426012, volume: 0.22970692995063424, height: 0.40834613415258575}
- {id: 2, label: BODY_ARM, length: 0.09291181021268159, volume: 0.18015372117727926,
  height: 0.5972222222222222}
- {id: 3, label: LEG_A, length: 0.29463135899848303, volume: 0.2718865212772605, height: 0.24317617866004956}
- {id: 4, label: HEAD_UPARM, length: 0.11511967331005753, volume: 0.20352433918640253,
  height: 0.7901433691756273}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
