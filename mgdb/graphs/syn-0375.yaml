id: syn-0375
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17540933582811022, volume: 0.10322380657160571,
  height: 0.8342607313195548}
- {id: 1, label: LEG_B, length: 0.24258249387158076, volume: 0.24752014879107254,
  height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.07715254308514204, volume: 0.19559826410415376, height: 0.6764705882352942}
- {id: 3, label: HEAD, length: 0.0729096654741587, volume: 0.10430874147551146, height: 0.9045045045045047}
- {id: 4, label: LOWBODY, length: 0.012080068906992782, volume: 0.010539367637941723,
  height: 0.5540540540540541}
- {id: 5, label: ARM_A, length: 0.18895184950305072, volume: 0.14832610043397396,
  height: 0.7219492219492218}
- {id: 6, label: LEG_A, length: 0.2309140433309648, volume: 0.19048357098574087, height: 0.2462462462462462}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
