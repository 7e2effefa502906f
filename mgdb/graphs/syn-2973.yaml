id: syn-2973
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.20849218234901562, volume: 0.22580645161290322,
  height: 0.4690992767915844}
- {id: 1, label: LOWBODY, length: 0.0786133455342899, volume: 0.1546512536124346,
  height: 0.6794871794871794}
- {id: 2, label: LEG_A, length: 0.24784624745369885, volume: 0.2793876435210498, height: 0.30074786324786323}
- {id: 3, label: ARM_B, length: 0.17253794100617847, volume: 0.10005467468562056,
  height: 0.9061164529914529}
- {id: 4, label: BODY, length: 0.02509476579894828, volume: 0.029680543622588457,
  height: 0.7965811965811966}
- {id: 5, label: ARM_A, length: 0.18780386354223866, volume: 0.09997656799187692,
  height: 0.7955840455840453}
- {id: 6, label: HEAD, length: 0.07961165431563026, volume: 0.11044286495352652, height: 0.9163614163614164}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
