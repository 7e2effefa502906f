id: syn-1047
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: HEAD, length: 0.0774035610201808, volume: 0.02251258055972455, height: 0.9374814814814814}
- {id: 1, label: ARM_B, length: 0.08055939967805076, volume: 0.09066831464642006,
  height: 0.8408888888888887}
- {id: 2, label: LOWARM_B, length: 0.07965148448366488, volume: 0.038403813896000706,
  height: 0.9763888888888888}
- {id: 3, label: HEAD, length: 0.06549789492971177, volume: 0.05968040964068155, height: 0.8730158730158729}
- {id: 4, label: BODY, length: 0.0653611972912135, volume: 0.15538094817692238, height: 0.6675555555555555}
- {id: 5, label: LEG_B, length: 0.21746111395148435, volume: 0.27297607486536596,
  height: 0.28085106382978714}
- {id: 6, label: HEAD, length: 0.07740356102018078, volume: 0.020128895559283128,
  height: 0.9374814814814815}
- {id: 7, label: LEG_A, length: 0.17645090346379777, volume: 0.21815131985521322,
  height: 0.44526315789473697}
- {id: 8, label: ARM_A, length: 0.08055939967805074, volume: 0.08819634501633265,
  height: 0.8408888888888887}
- {id: 9, label: LOWARM_A, length: 0.07965148448366487, volume: 0.033901297784055796,
  height: 0.9763888888888888}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [0, 9]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 8]
- [2, 3]
- [2, 6]
- [2, 9]
- [3, 4]
- [3, 6]
- [3, 8]
- [3, 9]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 7]
- [6, 8]
- [6, 9]
- [8, 9]
