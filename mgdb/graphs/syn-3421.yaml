id: syn-3421
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2174718188138247, volume: 0.10986175115207375, height: 0.8238351254480286}
- {id: 1, label: LEG_B, length: 0.2545561526087382, volume: 0.2739170506912443, height: 0.24324510614833192}
- {id: 2, label: LOWBODY, length: 0.07027622759831495, volume: 0.15428571428571428,
  height: 0.6021505376344086}
- {id: 3, label: BODY, length: 0.01626046481777846, volume: 0.01511520737327189, height: 0.6989247311827957}
- {id: 4, label: HEAD, length: 0.08489663830753966, volume: 0.12301075268817205, height: 0.8060299388572634}
- {id: 5, label: LEG_A, length: 0.21078950918868253, volume: 0.22943164362519206,
  height: 0.4084314729476019}
- {id: 6, label: ARM_A, length: 0.14574918866512154, volume: 0.09437788018433181,
  height: 0.6703836452940395}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
