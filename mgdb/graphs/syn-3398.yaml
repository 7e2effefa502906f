id: syn-3398
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19529056790035582, volume: 0.1105315017678085, height: 0.7964527027027027}
- {id: 1, label: LEG_B, length: 0.2242210267666173, volume: 0.2642438996116618, height: 0.24888392857142852}
- {id: 2, label: BODY, length: 0.06243225621826849, volume: 0.14577174984060745, height: 0.5870535714285715}
- {id: 3, label: HEAD, length: 0.0923843785991892, volume: 0.12026893873529243, height: 0.8585526315789472}
- {id: 4, label: LEG_A, length: 0.23038120261521333, volume: 0.2520141424679766, height: 0.24888392857142852}
- {id: 5, label: ARM_A, length: 0.19529056790035582, volume: 0.10716976757665335,
  height: 0.7964527027027027}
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
