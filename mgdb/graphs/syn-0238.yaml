id: syn-0238
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2474648863630249, volume: 0.0957430918595967, height: 0.7726883561643835}
- {id: 1, label: BODY_LEGS, length: 0.42112635473107574, volume: 0.7067961165048544,
  height: 0.36544410075121514}
- {id: 2, label: HEAD, length: 0.10454237060774031, volume: 0.10126960418222554, height: 0.9031963470319636}
- {id: 3, label: ARM_A, length: 0.22686638829815894, volume: 0.09619118745332338,
  height: 0.8376919883769198}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
