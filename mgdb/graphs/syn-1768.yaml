id: syn-1768
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17137340891675765, volume: 0.11863623764205856,
  height: 0.8755274261603376}
- {id: 1, label: HEAD, length: 0.07680288306129122, volume: 0.07622655455973389, height: 0.8600562587904359}
- {id: 2, label: BODY, length: 0.07610884534095508, volume: 0.19929779173981335, height: 0.6404272151898733}
- {id: 3, label: LEG_B, length: 0.24242555900001164, volume: 0.22840247620807536,
  height: 0.25747374091031505}
- {id: 4, label: ARM_A, length: 0.19710557164927614, volume: 0.15023560935045735,
  height: 0.9031344183242915}
- {id: 5, label: LEG_A, length: 0.2361837320317083, volume: 0.22720133049986138, height: 0.25026371308016876}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
