id: syn-3444
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03001762904190457, volume: 0.0038321167883211688,
  height: 0.8643761301989148}
- {id: 1, label: ARM_B, length: 0.15377334073271293, volume: 0.10194647201946473,
  height: 0.859608745684695}
- {id: 2, label: UNLABELED, length: 0.01836252291960789, volume: 0.0004866180048661801,
  height: 0.8639240506329112}
- {id: 3, label: LEG_B, length: 0.213604466689305, volume: 0.23959854014598544, height: 0.4191934059464233}
- {id: 4, label: BODY, length: 0.07046809051769466, volume: 0.1602798053527981, height: 0.6781193490054249}
- {id: 5, label: HEAD, length: 0.08193541244012481, volume: 0.1363138686131387, height: 0.8917018284106891}
- {id: 6, label: LEG_A, length: 0.22848867009169854, volume: 0.2532238442822385, height: 0.279970215934475}
- {id: 7, label: ARM_A, length: 0.15377334073271293, volume: 0.10042579075425793,
  height: 0.8596087456846948}
- {id: 8, label: UNLABELED, length: 0.018362522919607896, volume: 0.0007907542579075427,
  height: 0.8639240506329112}
- {id: 9, label: UNLABELED, length: 0.031214003914630733, volume: 0.003102189781021898,
  height: 0.860759493670886}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
