id: syn-0206
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.3481880184118993, volume: 0.1976796745517553, height: 0.7589743589743588}
- {id: 1, label: LEG_B, length: 0.24615407133813091, volume: 0.22510170257646528,
  height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.09072602168082643, volume: 0.22133494048515895, height: 0.6316742081447962}
- {id: 3, label: HEAD, length: 0.07243281909391522, volume: 0.12400180804580382, height: 0.8912820512820512}
- {id: 4, label: LEG_A, length: 0.24249906947522823, volume: 0.2318818743408166, height: 0.2575091575091575}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
