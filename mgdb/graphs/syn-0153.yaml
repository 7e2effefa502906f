id: syn-0153
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16468965450735665, volume: 0.09272055278804438,
  height: 0.7893899204244031}
- {id: 1, label: LEG_B, length: 0.2535649463209833, volume: 0.24007713321549096, height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.08420991859365742, volume: 0.21790133376185122, height: 0.6240384615384615}
- {id: 3, label: HEAD, length: 0.08351243747296418, volume: 0.11361079865016875, height: 0.8836538461538461}
- {id: 4, label: LEG_A, length: 0.24933338859768198, volume: 0.24441587658685524,
  height: 0.2575091575091575}
- {id: 5, label: ARM_A, length: 0.16468965450735662, volume: 0.09127430499758961,
  height: 0.7893899204244031}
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
