id: syn-0682
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+t_pose+arm_raised_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: t_pose
  left_arm_pose: arm_raised_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17910602080538948, volume: 0.1019903294726189, height: 0.7541322314049587}
- {id: 1, label: LEG_B, length: 0.24542240615746994, volume: 0.2470482401889126, height: 0.22896518375241767}
- {id: 2, label: BODY, length: 0.07169758435230486, volume: 0.1881254919599685, height: 0.5632102272727273}
- {id: 3, label: HEAD, length: 0.08049933963045988, volume: 0.12245586416282468, height: 0.7549715909090908}
- {id: 4, label: LEG_A, length: 0.24892362785751124, volume: 0.2363656808725964, height: 0.22872340425531906}
- {id: 5, label: ARM_A, length: 0.17435102119686455, volume: 0.10401439334307883,
  height: 0.82421875}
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
