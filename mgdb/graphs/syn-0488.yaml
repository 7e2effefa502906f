id: syn-0488
topology: ARM+BODY+HEAD+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.15979897688945363, volume: 0.09898882384246939,
  height: 0.8735802469135803}
- {id: 1, label: HEAD, length: 0.054068668181969155, volume: 0.05513571048430016,
  height: 0.8466666666666667}
- {id: 2, label: BODY, length: 0.014739504283678507, volume: 0.01234699308142629,
  height: 0.7614814814814815}
- {id: 3, label: HEAD_UPARM, length: 0.22497494133950866, volume: 0.1764768493879723,
  height: 0.89953216374269}
- {id: 4, label: LOWBODY, length: 0.07841867150153382, volume: 0.21788185204896218,
  height: 0.6461111111111112}
- {id: 5, label: LEG_B, length: 0.23858183532986807, volume: 0.22437466737626396,
  height: 0.2623280423280423}
- {id: 6, label: LEG_A, length: 0.22941740247398823, volume: 0.2147951037786056, height: 0.2604232804232804}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
