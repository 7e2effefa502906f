id: syn-4173
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 60
nodes:
- {id: 0, label: LOWBODY, length: 0.09631121828548916, volume: 0.2255520504731861,
  height: 0.6506849315068493}
- {id: 1, label: LEG_B, length: 0.24142631266739675, volume: 0.20439011566771817,
  height: 0.2619047619047619}
- {id: 2, label: ARM_B, length: 0.1766331432722047, volume: 0.11106729758149315, height: 0.7198866320264525}
- {id: 3, label: LEG_A, length: 0.24441449930990625, volume: 0.24369085173501576,
  height: 0.27564316739057804}
- {id: 4, label: BODY, length: 0.015759024445148505, volume: 0.01629863301787592,
  height: 0.7808219178082191}
- {id: 5, label: HEAD, length: 0.09054301499970484, volume: 0.11829652996845426, height: 0.8972602739726028}
- {id: 6, label: ARM_A, length: 0.13491278702014975, volume: 0.08070452155625656,
  height: 0.6883561643835616}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
