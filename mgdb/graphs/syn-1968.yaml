id: syn-1968
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+legs_together+knee_raised_l+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: legs_together
  left_arm_pose: knee_raised_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.23891983802206204, volume: 0.10455185358986392,
  height: 0.7865259740259741}
- {id: 1, label: BODY_LEGS, length: 0.3973684421786839, volume: 0.6800563115908025,
  height: 0.3776540919398062}
- {id: 2, label: HEAD, length: 0.10237751021044947, volume: 0.11337400281557955, height: 0.9017857142857142}
- {id: 3, label: ARM_A, length: 0.2613342095888046, volume: 0.1020178320037541, height: 0.7426210153482881}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
