id: syn-2982
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.08208699574909399, volume: 0.19203007518796994, height: 0.5655709342560553}
- {id: 1, label: LEG_B, length: 0.2512529571822504, volume: 0.25330827067669176, height: 0.2379679144385027}
- {id: 2, label: LEG_A, length: 0.2361704870113492, volume: 0.23932330827067672, height: 0.24078431372549022}
- {id: 3, label: ARM_B, length: 0.16441398095770063, volume: 0.09729323308270678,
  height: 0.8398580121703855}
- {id: 4, label: HEAD, length: 0.08401230358757296, volume: 0.1180451127819549, height: 0.7700367647058823}
- {id: 5, label: ARM_A, length: 0.18206327551203286, volume: 0.1, height: 0.7647950089126561}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
