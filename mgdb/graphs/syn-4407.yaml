id: syn-4407
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1830
nodes:
- {id: 0, label: ARM_B, length: 0.18281786143293907, volume: 0.09562982005141388,
  height: 0.8815718157181571}
- {id: 1, label: LOWBODY, length: 0.125285132276262, volume: 0.3458868894601542, height: 0.6097560975609758}
- {id: 2, label: BODY, length: 0.01586521393542461, volume: 0.010411311053984577,
  height: 0.7710027100271003}
- {id: 3, label: HEAD, length: 0.07804941574998628, volume: 0.11401028277634961, height: 0.8716608594657373}
- {id: 4, label: LEG_B, length: 0.23026268602516906, volume: 0.1724935732647815, height: 0.21602787456445993}
- {id: 5, label: LEG_A, length: 0.22871918800183733, volume: 0.16491002570694088,
  height: 0.22652439024390245}
- {id: 6, label: ARM_A, length: 0.13900050257838173, volume: 0.09665809768637533,
  height: 0.7827050997782704}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [4, 5]
