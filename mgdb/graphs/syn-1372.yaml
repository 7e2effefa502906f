id: syn-1372
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2562156761645855, volume: 0.21710526315789475,
  height: 0.8975886524822694}
- {id: 1, label: UNLABELED, length: 0.014626853830044792, volume: 0.00618421052631579,
  height: 0.8133333333333334}
- {id: 2, label: BODY, length: 0.08812810031616541, volume: 0.22460526315789472, height: 0.6861728395061729}
- {id: 3, label: LEG_B, length: 0.24557073480714295, volume: 0.2393421052631579, height: 0.257233560090703}
- {id: 4, label: ARM_A, length: 0.16281195307548957, volume: 0.09381578947368421,
  height: 0.9123809523809524}
- {id: 5, label: LEG_A, length: 0.2326466818065718, volume: 0.21894736842105264, height: 0.2737373737373736}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
