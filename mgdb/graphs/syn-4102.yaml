id: syn-4102
topology: ARM*2+BODY+HEAD+LEG*2/c4
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 600
nodes:
- {id: 0, label: LEG_B, length: 0.06925259083146847, volume: 0.041161928306551306,
  height: 0.24600520252694164}
- {id: 1, label: LEG_A, length: 0.08116493665701345, volume: 0.12793572311495674,
  height: 0.42028985507246375}
- {id: 2, label: ARM_B, length: 0.13658272979593444, volume: 0.10704573547589619,
  height: 0.7326892109500807}
- {id: 3, label: HEAD, length: 0.08246675442162366, volume: 0.10309023485784921, height: 0.8975845410628019}
- {id: 4, label: BODY, length: 0.030412980627380938, volume: 0.025587144622991352,
  height: 0.7584541062801934}
- {id: 5, label: LEG_A, length: 0.04101586124381105, volume: 0.013597033374536468,
  height: 0.3188405797101449}
- {id: 6, label: LOWBODY, length: 0.10560889746608719, volume: 0.24313967861557484,
  height: 0.6384439359267734}
- {id: 7, label: LEG_B, length: 0.05120248556804244, volume: 0.029048207663782452,
  height: 0.08067632850241548}
- {id: 8, label: LEG_B, length: 0.031992540765688283, volume: 0.010135970333745366,
  height: 0.18743961352657004}
- {id: 9, label: ARM_A, length: 0.15950053215941135, volume: 0.1012360939431397, height: 0.8024897807506503}
- {id: 10, label: LEG_A, length: 0.09838092126007017, volume: 0.04783683559950557,
  height: 0.10869565217391303}
- {id: 11, label: LEG_B, length: 0.08335046771759834, volume: 0.13312731767614341,
  height: 0.3985507246376812}
- {id: 12, label: LEG_A, length: 0.029068301485870245, volume: 0.017058096415327566,
  height: 0.25362318840579706}
edges:
- [0, 1]
- [0, 5]
- [0, 7]
- [0, 8]
- [1, 5]
- [1, 6]
- [1, 11]
- [2, 3]
- [2, 4]
- [2, 6]
- [2, 9]
- [3, 4]
- [3, 6]
- [3, 9]
- [4, 6]
- [4, 9]
- [5, 11]
- [5, 12]
- [6, 9]
- [6, 11]
- [7, 8]
- [8, 10]
- [8, 12]
- [10, 12]
- [11, 12]
