id: syn-3347
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20282068817363427, volume: 0.09277425529369542,
  height: 0.7450388265746332}
- {id: 1, label: LEG_B, length: 0.21416572641791445, volume: 0.20851776528292856,
  height: 0.22749496692551047}
- {id: 2, label: BODY, length: 0.012050360485675883, volume: 0.01022849623160665,
  height: 0.6721311475409836}
- {id: 3, label: HEAD, length: 0.09912873090246803, volume: 0.12692905849982053, height: 0.8442622950819673}
- {id: 4, label: ARM_A, length: 0.1862039956338058, volume: 0.10850580212944132, height: 0.837090163934426}
- {id: 5, label: LOWBODY, length: 0.06781299296869218, volume: 0.1342265821270487,
  height: 0.5646630236794171}
- {id: 6, label: LEG_A, length: 0.21781750541780942, volume: 0.31881804043545875,
  height: 0.2525165372447512}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
