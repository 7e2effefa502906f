id: syn-4053
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2040
nodes:
- {id: 0, label: ARM_B, length: 0.13489159481958496, volume: 0.0748663101604278, height: 0.7596450617283949}
- {id: 1, label: LEG_B, length: 0.2145651057826339, volume: 0.1617320986044085, height: 0.19297542735042736}
- {id: 2, label: LEG_A, length: 0.049019072821342484, volume: 0.037172296856658404,
  height: 0.3136574074074074}
- {id: 3, label: BODY, length: 0.015206893508932886, volume: 0.017347071866440588,
  height: 0.6753472222222222}
- {id: 4, label: HEAD, length: 0.0746539292534703, volume: 0.12247293595930611, height: 0.7920386904761907}
- {id: 5, label: LOWBODY, length: 0.03341383929340175, volume: 0.07656188861353853,
  height: 0.42187499999999994}
- {id: 6, label: ARM_A, length: 0.17639551673919998, volume: 0.09925655406286683,
  height: 0.8037109375}
- {id: 7, label: LOWBODY, length: 0.06288458434885845, volume: 0.16890569975218467,
  height: 0.5616987179487178}
- {id: 8, label: LEG_A, length: 0.2389694634325753, volume: 0.2416851441241685, height: 0.25347222222222227}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
