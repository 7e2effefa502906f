id: syn-0957
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1538560325294525, volume: 0.10803202252133369, height: 0.8573717948717949}
- {id: 1, label: LEG_B, length: 0.22673119845000006, volume: 0.2360341338963667, height: 0.42181069958847744}
- {id: 2, label: BODY, length: 0.06937402203736782, volume: 0.15483416908595057, height: 0.680911680911681}
- {id: 3, label: HEAD, length: 0.15128675211319983, volume: 0.14586082519574206, height: 0.9315134099616855}
- {id: 4, label: LEG_A, length: 0.2482640552037725, volume: 0.25345297791853616, height: 0.27942386831275706}
- {id: 5, label: ARM_A, length: 0.15048793966620722, volume: 0.10178587138207093,
  height: 0.856837606837607}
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
