id: syn-3399
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16949462978326943, volume: 0.11483886483886485,
  height: 0.8263063063063063}
- {id: 1, label: LEG_B, length: 0.24509752162953216, volume: 0.2457912457912458, height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.0767307236297552, volume: 0.16750841750841752, height: 0.6274509803921569}
- {id: 3, label: HEAD, length: 0.09050787879033032, volume: 0.1216931216931217, height: 0.8792982456140349}
- {id: 4, label: LEG_A, length: 0.23516996689793407, volume: 0.2371933621933622, height: 0.2763888888888889}
- {id: 5, label: ARM_A, length: 0.18299927926917867, volume: 0.11297498797498798,
  height: 0.8256666666666667}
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
