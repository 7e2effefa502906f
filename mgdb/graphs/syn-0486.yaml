id: syn-0486
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWBODY, length: 0.051504163098068115, volume: 0.12048849634718131,
  height: 0.6570268899036021}
- {id: 1, label: LEG_B, length: 0.22792124201488775, volume: 0.2292007414676698, height: 0.2883815322171485}
- {id: 2, label: ARM_B, length: 0.1358672084259308, volume: 0.095409442808854, height: 0.7980330172110993}
- {id: 3, label: LOWBODY, length: 0.08759578952345526, volume: 0.037618580307491,
  height: 0.6780821917808217}
- {id: 4, label: LEG_A, length: 0.22889555921551352, volume: 0.25100861410969355,
  height: 0.329586699449713}
- {id: 5, label: BODY, length: 0.017947638782983152, volume: 0.027041762076109477,
  height: 0.7442922374429224}
- {id: 6, label: UNLABELED, length: 0.01452013087950606, volume: 0.007305637335077963,
  height: 0.7838660578386606}
- {id: 7, label: HEAD, length: 0.07576862091051975, volume: 0.12932068476720096, height: 0.9038051750380518}
- {id: 8, label: ARM_A, length: 0.12469049599746218, volume: 0.09366481299749209,
  height: 0.7700290577002906}
- {id: 9, label: UNLABELED, length: 0.0352891511516734, volume: 0.008941227783229746,
  height: 0.6979778212654925}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 6]
- [2, 7]
- [3, 5]
- [3, 8]
- [3, 9]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [8, 9]
