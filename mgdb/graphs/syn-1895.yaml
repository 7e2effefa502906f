id: syn-1895
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2545826070609649, volume: 0.09971644612476371, height: 0.8227654698242932}
- {id: 1, label: BODY_LEGS, length: 0.41191657168901585, volume: 0.6809073724007562,
  height: 0.3776540919398062}
- {id: 2, label: HEAD, length: 0.1037830149459423, volume: 0.11597353497164463, height: 0.9017857142857142}
- {id: 3, label: ARM_A, length: 0.2297178063040769, volume: 0.10340264650283554, height: 0.8468296409472883}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
