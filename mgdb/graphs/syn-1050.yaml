id: syn-1050
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1789657089387777, volume: 0.12998879406947678, height: 0.9046283309957925}
- {id: 1, label: BODY, length: 0.08108697358208077, volume: 0.19532798896646839, height: 0.6313405797101449}
- {id: 2, label: HEAD, length: 0.07408856552541924, volume: 0.08654426342556676, height: 0.8685990338164252}
- {id: 3, label: LEG_B, length: 0.2519369472062594, volume: 0.24816826135677958, height: 0.2594556380346412}
- {id: 4, label: ARM_A, length: 0.1789657089387777, volume: 0.12361003361779156, height: 0.9046283309957925}
- {id: 5, label: LEG_A, length: 0.23495609580868518, volume: 0.21636065856391692,
  height: 0.2732414280664546}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
