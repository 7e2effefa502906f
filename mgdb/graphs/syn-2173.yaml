id: syn-2173
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2337440957534885, volume: 0.22331691297208534, height: 0.25964207101157993}
- {id: 1, label: BODY, length: 0.1044488401640225, volume: 0.23287057769816388, height: 0.6418670132120424}
- {id: 2, label: LEG_A, length: 0.23920926787529576, volume: 0.2335423197492163, height: 0.2593549621973394}
- {id: 3, label: ARM_B, length: 0.1734142521318136, volume: 0.10419465591879384, height: 0.9093986459577855}
- {id: 4, label: HEAD, length: 0.0692395800744467, volume: 0.1167338408717719, height: 0.8452380952380952}
- {id: 5, label: ARM_A, length: 0.179943964000933, volume: 0.08934169278996863, height: 0.7955908289241622}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
