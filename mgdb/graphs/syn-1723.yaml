id: syn-1723
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1567659130886882, volume: 0.09771309771309772, height: 0.8483853311439518}
- {id: 1, label: BODY, length: 0.021588357405875662, volume: 0.03184653184653185,
  height: 0.6743295019157087}
- {id: 2, label: LOWBODY, length: 0.08116257224168126, volume: 0.16953316953316955,
  height: 0.5747126436781609}
- {id: 3, label: LEG_B, length: 0.24142741067286672, volume: 0.24021924021924024,
  height: 0.25862068965517243}
- {id: 4, label: HEAD, length: 0.06868143985118884, volume: 0.11434511434511435, height: 0.7755883962780514}
- {id: 5, label: ARM_A, length: 0.18147982644497856, volume: 0.10508410508410508,
  height: 0.6307007786429366}
- {id: 6, label: LEG_A, length: 0.24889448029472072, volume: 0.24125874125874128,
  height: 0.2423575446319393}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 6]
