id: syn-2591
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18679866115710922, volume: 0.09559126493613515,
  height: 0.7601291364003228}
- {id: 1, label: LOWBODY, length: 0.06145288162793133, volume: 0.1526576019777503,
  height: 0.6195856873822976}
- {id: 2, label: LEG_B, length: 0.22983691914842455, volume: 0.2664812525751957, height: 0.30893682588597854}
- {id: 3, label: HEAD, length: 0.08825349550000183, volume: 0.1126905644829007, height: 0.8961864406779663}
- {id: 4, label: BODY, length: 0.019566512698782332, volume: 0.02554594149155336,
  height: 0.7528248587570622}
- {id: 5, label: LEG_A, length: 0.24244162084598095, volume: 0.25751957148743304,
  height: 0.2760828625235404}
- {id: 6, label: ARM_A, length: 0.17164990902176963, volume: 0.08951380304903174,
  height: 0.8660470202296334}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
