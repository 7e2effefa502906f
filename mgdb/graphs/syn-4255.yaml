id: syn-4255
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.11882776894263533, volume: 0.08993882597943512,
  height: 0.7230263157894739}
- {id: 1, label: LEG_B, length: 0.24288012412266924, volume: 0.2184042691656905, height: 0.27073365231259955}
- {id: 2, label: UNLABELED, length: 0.013002331699377877, volume: 0.00598724456592477,
  height: 0.7763157894736842}
- {id: 3, label: HEAD, length: 0.09361182921830208, volume: 0.14252245216712225, height: 0.894736842105263}
- {id: 4, label: BODY, length: 0.08630968909822356, volume: 0.20317584276975142, height: 0.6639254385964913}
- {id: 5, label: ARM_A, length: 0.18710731477054288, volume: 0.10191331511128467,
  height: 0.7109507640067911}
- {id: 6, label: LEG_A, length: 0.25826094214824896, volume: 0.23805805024079138,
  height: 0.27069031273836763}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
