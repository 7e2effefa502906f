id: syn-0963
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1704562844144328, volume: 0.10832143756822572, height: 0.5514652014652014}
- {id: 1, label: LEG_B, length: 0.23314919716719856, volume: 0.26442186581576965,
  height: 0.2003861003861004}
- {id: 2, label: LOWBODY, length: 0.06224599784903338, volume: 0.15072634142245364,
  height: 0.4864468864468864}
- {id: 3, label: LEG_A, length: 0.23570901437561986, volume: 0.2656814174154002, height: 0.20000000000000004}
- {id: 4, label: LOWBODY, length: 0.02536398343399119, volume: 0.035183474683012854,
  height: 0.6083333333333333}
- {id: 5, label: HEAD, length: 0.07564844793057977, volume: 0.10680997564866909, height: 0.7282051282051283}
- {id: 6, label: BODY, length: 0.025064929850219853, volume: 0.022839869006633644,
  height: 0.6630952380952381}
- {id: 7, label: UNLABELED, length: 0.029631138858930185, volume: 0.006297757998152659,
  height: 0.7214285714285715}
- {id: 8, label: ARM_A, length: 0.14273100611999434, volume: 0.03971786044168277,
  height: 0.8363095238095237}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
