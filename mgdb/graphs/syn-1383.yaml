id: syn-1383
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1974276002783778, volume: 0.113808197373657, height: 0.7983193277310924}
- {id: 1, label: LEG_B, length: 0.21946074994522255, volume: 0.24724764557633638,
  height: 0.3141045001510118}
- {id: 2, label: BODY, length: 0.0678937871012935, volume: 0.19379228014325509, height: 0.6761904761904762}
- {id: 3, label: HEAD, length: 0.09146416993478591, volume: 0.11593049476057833, height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.23488217807065215, volume: 0.2399522483087943, height: 0.2922077922077922}
- {id: 5, label: ARM_A, length: 0.18887151466966812, volume: 0.08926913383737897,
  height: 0.744724025974026}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
