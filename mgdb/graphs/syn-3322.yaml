id: syn-3322
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14798849446990095, volume: 0.10447671986133523,
  height: 0.7824976045991695}
- {id: 1, label: LEG_B, length: 0.21740483938300592, volume: 0.23178530870838565,
  height: 0.2195690157251019}
- {id: 2, label: HEAD, length: 0.056867490586914045, volume: 0.030063953140876218,
  height: 0.7681518151815182}
- {id: 3, label: HEAD, length: 0.04455026233611408, volume: 0.043631582093120555,
  height: 0.7983798379837985}
- {id: 4, label: HEAD, length: 0.05703756600128898, volume: 0.05176020560635945, height: 0.7277227722772276}
- {id: 5, label: BODY, length: 0.08312037907256363, volume: 0.20996951766182534, height: 0.5544554455445544}
- {id: 6, label: UNLABELED, length: 0.009572570755203798, volume: 0.0035861574323112783,
  height: 0.6534653465346535}
- {id: 7, label: LEG_A, length: 0.20427901191413136, volume: 0.23214392445161677,
  height: 0.22853101636694284}
- {id: 8, label: ARM_A, length: 0.06897670852937106, volume: 0.06975076205845437,
  height: 0.7056105610561055}
- {id: 9, label: LOWARM_A, length: 0.11020267695150625, volume: 0.02283186898571514,
  height: 0.8861386138613861}
edges:
- [0, 5]
- [0, 6]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 8]
- [2, 9]
- [3, 4]
- [3, 8]
- [3, 9]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 8]
- [8, 9]
