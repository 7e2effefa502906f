id: syn-3107
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.2978190899565571, volume: 0.20104476529057533, height: 0.7790290290290289}
- {id: 1, label: LOWBODY, length: 0.05254255838248438, volume: 0.044112312268736846,
  height: 0.6576576576576577}
- {id: 2, label: LEG_B, length: 0.24358171927915284, volume: 0.24261771747805266,
  height: 0.25955955955955956}
- {id: 3, label: BODY, length: 0.037922983623739026, volume: 0.02611913226438366,
  height: 0.8503503503503504}
- {id: 4, label: LOWBODY, length: 0.041972227848685366, volume: 0.09105419719944859,
  height: 0.5940940940940941}
- {id: 5, label: HEAD, length: 0.04081178046006458, volume: 0.09301313211927736, height: 0.9316134316134314}
- {id: 6, label: LOWBODY, length: 0.043317220672641, volume: 0.06856272219400711,
  height: 0.7167167167167166}
- {id: 7, label: UNLABELED, length: 0.022449522451627846, volume: 0.00935935572807081,
  height: 0.8225225225225226}
- {id: 8, label: LEG_A, length: 0.21958289732504802, volume: 0.22411666545744757,
  height: 0.2703681942812379}
edges:
- [0, 6]
- [0, 7]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 8]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 7]
