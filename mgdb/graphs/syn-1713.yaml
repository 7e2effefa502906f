id: syn-1713
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23455067995465884, volume: 0.21929163526752074,
  height: 0.21587377480277303}
- {id: 1, label: LOWBODY, length: 0.08903610721393765, volume: 0.21778447626224567,
  height: 0.5674157303370785}
- {id: 2, label: ARM_B, length: 0.17386172360603824, volume: 0.08882818387339865,
  height: 0.8651685393258426}
- {id: 3, label: LEG_A, length: 0.22683726611438107, volume: 0.25103617181612664,
  height: 0.22639254123834565}
- {id: 4, label: BODY, length: 0.015721665418071913, volume: 0.01836850037678975,
  height: 0.6797752808988764}
- {id: 5, label: HEAD, length: 0.10145672438280934, volume: 0.11558025621703091, height: 0.7765293383270911}
- {id: 6, label: ARM_A, length: 0.0797226379413699, volume: 0.06791635267520724, height: 0.7161048689138577}
- {id: 7, label: LOWARM_A, length: 0.07881319536873303, volume: 0.021194423511680487,
  height: 0.8651685393258426}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
