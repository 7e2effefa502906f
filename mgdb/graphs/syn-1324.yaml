id: syn-1324
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16560424166150858, volume: 0.08361566607941456,
  height: 0.6500000000000002}
- {id: 1, label: BODY, length: 0.01390935382175469, volume: 0.016668925328635315,
  height: 0.712962962962963}
- {id: 2, label: HEAD, length: 0.07391373320953028, volume: 0.1119392871662827, height: 0.8095238095238095}
- {id: 3, label: LOWBODY, length: 0.08107814583994569, volume: 0.19745222929936304,
  height: 0.6016865079365079}
- {id: 4, label: LEG_B, length: 0.2544223903066975, volume: 0.2551836292180512, height: 0.2298347910592809}
- {id: 5, label: ARM_A, length: 0.1692952570943761, volume: 0.09811627591814609, height: 0.8335978835978836}
- {id: 6, label: LEG_A, length: 0.24177687806618717, volume: 0.23702398699010707,
  height: 0.24560041407867492}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
