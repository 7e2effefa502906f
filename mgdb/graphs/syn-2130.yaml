id: syn-2130
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17767828212048156, volume: 0.09656508456895908,
  height: 0.7090671885192432}
- {id: 1, label: BODY, length: 0.01719987112305523, volume: 0.015498099992548989,
  height: 0.7808219178082191}
- {id: 2, label: HEAD, length: 0.08809762835130644, volume: 0.14238879368154383, height: 0.9035007610350076}
- {id: 3, label: LOWBODY, length: 0.07589966743008637, volume: 0.17085165039862898,
  height: 0.658143074581431}
- {id: 4, label: LEG_B, length: 0.25828103933254026, volume: 0.25378138737798966,
  height: 0.2712924359737941}
- {id: 5, label: ARM_A, length: 0.1281199937083914, volume: 0.10036509947097831, height: 0.7225483800826268}
- {id: 6, label: LEG_A, length: 0.2547235179341387, volume: 0.22054988450935098, height: 0.27926525529265256}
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
