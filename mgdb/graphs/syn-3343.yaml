id: syn-3343
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.19764374528584036, volume: 0.21170556107249255,
  height: 0.4855358316896777}
- {id: 1, label: LOWBODY, length: 0.06460519379373145, volume: 0.12003475670307846,
  height: 0.6987179487179486}
- {id: 2, label: BODY_LEGS, length: 0.2470792972778716, volume: 0.28848063555114206,
  height: 0.30769230769230765}
- {id: 3, label: BODY, length: 0.026909259205416144, volume: 0.03035004965243297,
  height: 0.8155270655270656}
- {id: 4, label: ARM_B, length: 0.14513303225149174, volume: 0.10309086395233368,
  height: 0.9256715506715506}
- {id: 5, label: LOWBODY, length: 0.053759610148650036, volume: 0.037487586891757706,
  height: 0.7435897435897436}
- {id: 6, label: ARM_A, length: 0.15958580005492376, volume: 0.08794687189672296,
  height: 0.8142968142968144}
- {id: 7, label: HEAD, length: 0.06182391915891049, volume: 0.1160004965243297, height: 0.9291310541310543}
- {id: 8, label: UNLABELED, length: 0.04346014282316456, volume: 0.00490317775571003,
  height: 0.8173076923076922}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 7]
- [5, 6]
- [6, 8]
