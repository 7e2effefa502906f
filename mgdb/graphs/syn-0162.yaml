id: syn-0162
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03948918302576426, volume: 0.004916732751784299,
  height: 0.6923076923076922}
- {id: 1, label: ARM_B, length: 0.16633651290647425, volume: 0.10087232355273593,
  height: 0.7717948717948716}
- {id: 2, label: LEG_B, length: 0.22679360346692584, volume: 0.23727200634417128,
  height: 0.24858299595141695}
- {id: 3, label: BODY, length: 0.0753190500603971, volume: 0.1992069785884219, height: 0.6240384615384615}
- {id: 4, label: HEAD, length: 0.07469520887490484, volume: 0.11467089611419509, height: 0.8836538461538461}
- {id: 5, label: LEG_A, length: 0.2230088128707882, volume: 0.24123711340206186, height: 0.2575091575091575}
- {id: 6, label: ARM_A, length: 0.16887267558424393, volume: 0.09817605075337034,
  height: 0.7714529914529913}
- {id: 7, label: UNLABELED, length: 0.025484953210501617, volume: 0.003647898493259318,
  height: 0.6871794871794872}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
