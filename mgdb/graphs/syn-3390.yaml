id: syn-3390
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1676291185367847, volume: 0.10600105590426467, height: 0.7982390873015873}
- {id: 1, label: LEG_B, length: 0.2282435825237256, volume: 0.21035959406347157, height: 0.2851731601731602}
- {id: 2, label: HEAD, length: 0.086507709353107, volume: 0.11714671203144249, height: 0.903828197945845}
- {id: 3, label: BODY, length: 0.09506547321529629, volume: 0.2594004810230539, height: 0.6557067271352987}
- {id: 4, label: ARM_A, length: 0.19230689604346962, volume: 0.09972429166422245,
  height: 0.7488328664799253}
- {id: 5, label: LEG_A, length: 0.2302472203276168, volume: 0.2073678653135449, height: 0.26785714285714285}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
