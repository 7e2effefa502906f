id: syn-2136
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.20772505417593368, volume: 0.19790616518030243,
  height: 0.4679783950617285}
- {id: 1, label: BODY, length: 0.08498073113058181, volume: 0.1667312911981388, height: 0.6944444444444443}
- {id: 2, label: BODY_LEGS, length: 0.2550599308065027, volume: 0.293679720822024,
  height: 0.3046296296296297}
- {id: 3, label: ARM_B, length: 0.17313494399012416, volume: 0.11616905777433112,
  height: 0.9069444444444443}
- {id: 4, label: UNLABELED, length: 0.013158094221451257, volume: 0.004730515703761148,
  height: 0.8055555555555556}
- {id: 5, label: HEAD, length: 0.08225560058982771, volume: 0.1149282667700659, height: 0.9097222222222223}
- {id: 6, label: ARM_A, length: 0.18368564508557877, volume: 0.1058549825513765, height: 0.7975589225589227}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
