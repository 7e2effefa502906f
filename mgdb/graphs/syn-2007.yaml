id: syn-2007
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together+lunge_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.25404947239578973, volume: 0.10083793563130834,
  height: 0.7422274695001968}
- {id: 1, label: BODY_LEGS, length: 0.4003488710603046, volume: 0.6883450771281661,
  height: 0.3776540919398062}
- {id: 2, label: HEAD, length: 0.10042974332864187, volume: 0.11607312892782329, height: 0.9017857142857142}
- {id: 3, label: ARM_A, length: 0.24517191321526385, volume: 0.09474385831270235,
  height: 0.877387318563789}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
