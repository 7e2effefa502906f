id: syn-2930
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: LEG_B, length: 0.2560219013956178, volume: 0.25364462286076483, height: 0.277437106918239}
- {id: 1, label: BODY, length: 0.07079110103384231, volume: 0.1681808578068878, height: 0.7057291666666666}
- {id: 2, label: ARM_A, length: 0.20232886546781878, volume: 0.10976125079230932,
  height: 0.9051829268292683}
- {id: 3, label: HEAD_UPARM, length: 0.24762061056133722, volume: 0.22533276991337417,
  height: 0.952551020408163}
- {id: 4, label: LEG_A, length: 0.22323752154138402, volume: 0.24308049862666384,
  height: 0.4703014184397161}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
