id: syn-1331
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15662947481739753, volume: 0.08792079207920792,
  height: 0.7109053497942386}
- {id: 1, label: UNLABELED, length: 0.012711222455512532, volume: 0.009768976897689768,
  height: 0.7916666666666666}
- {id: 2, label: HEAD, length: 0.08438927752448395, volume: 0.10943894389438942, height: 0.9027777777777777}
- {id: 3, label: LEG_B, length: 0.2541307541602399, volume: 0.24924092409240922, height: 0.25831228956228963}
- {id: 4, label: BODY, length: 0.08635246395745276, volume: 0.21267326732673264, height: 0.6661220043572986}
- {id: 5, label: ARM_A, length: 0.17601569405532497, volume: 0.09993399339933992,
  height: 0.7023809523809523}
- {id: 6, label: LEG_A, length: 0.2297711130295884, volume: 0.231023102310231, height: 0.2765046296296296}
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
