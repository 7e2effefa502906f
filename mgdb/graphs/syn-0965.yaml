id: syn-0965
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18369209124350067, volume: 0.10610707088407957,
  height: 0.5962500000000001}
- {id: 1, label: BODY, length: 0.08074248070893233, volume: 0.19293787785858232, height: 0.5445312499999999}
- {id: 2, label: LEG_B, length: 0.2508666090377314, volume: 0.2529571541224919, height: 0.22378048780487803}
- {id: 3, label: HEAD, length: 0.07474278463266663, volume: 0.12371856654692019, height: 0.7491666666666666}
- {id: 4, label: ARM_A, length: 0.17599813466501135, volume: 0.10435468325593622,
  height: 0.8191666666666666}
- {id: 5, label: LEG_A, length: 0.2339578997121575, volume: 0.21992464733198985, height: 0.23567073170731703}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
