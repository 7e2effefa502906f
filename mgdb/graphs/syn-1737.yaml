id: syn-1737
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.181410842891645, volume: 0.08412803323576622, height: 0.9115384615384614}
- {id: 1, label: LEG_B, length: 0.20769637514122927, volume: 0.270229440090643, height: 0.30450450450450445}
- {id: 2, label: HEAD, length: 0.07444103369997733, volume: 0.10716646209045416, height: 0.8753846153846153}
- {id: 3, label: BODY, length: 0.07716047576913293, volume: 0.031064111037673495,
  height: 0.753333333333333}
- {id: 4, label: LOWBODY, length: 0.0654537286177981, volume: 0.15862524785194979,
  height: 0.6317554240631164}
- {id: 5, label: LEG_A, length: 0.21843201573597015, volume: 0.26494193182891135,
  height: 0.24993894993895}
- {id: 6, label: ARM_A, length: 0.1754055281442473, volume: 0.08384477386460203, height: 0.8729603729603731}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
