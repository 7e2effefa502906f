id: syn-1398
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16924216334451087, volume: 0.09875727128503438,
  height: 0.7723492723492722}
- {id: 1, label: LEG_B, length: 0.24342989521926, volume: 0.2392913802221047, height: 0.2828624078624079}
- {id: 2, label: BODY, length: 0.08191480196705822, volume: 0.21536224219989422, height: 0.676470588235294}
- {id: 3, label: HEAD, length: 0.07771411086355796, volume: 0.1118455843469064, height: 0.9045045045045045}
- {id: 4, label: LEG_A, length: 0.258456865261102, volume: 0.2382337387625595, height: 0.2610695802185163}
- {id: 5, label: ARM_A, length: 0.1692421633445109, volume: 0.09650978318350079, height: 0.7723492723492722}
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
