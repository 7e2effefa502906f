id: syn-2639
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24577079369516733, volume: 0.23450134770889486,
  height: 0.2775213675213675}
- {id: 1, label: LOWBODY, length: 0.0799824838412788, volume: 0.2008086253369272,
  height: 0.73281045751634}
- {id: 2, label: LEG_A, length: 0.2508065378335817, volume: 0.24051420277835367, height: 0.28322440087145967}
- {id: 3, label: ARM_B, length: 0.17096080412190406, volume: 0.10781671159029647,
  height: 0.8782795698924729}
- {id: 4, label: BODY, length: 0.016339522979117015, volume: 0.024155090192826037,
  height: 0.86}
- {id: 5, label: HEAD, length: 0.05194845193543365, volume: 0.11569562512958738, height: 0.94}
- {id: 6, label: ARM_A, length: 0.18419140559351746, volume: 0.07650839726311423,
  height: 0.8921212121212122}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
