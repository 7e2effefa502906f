id: syn-1370
topology: ARM_C+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.3123590083428855, volume: 0.19836992243985804, height: 0.8425974025974025}
- {id: 1, label: LOWBODY, length: 0.07863386128200754, volume: 0.17273563822794796,
  height: 0.6623376623376623}
- {id: 2, label: HEAD_UPARM, length: 0.10223328418041434, volume: 0.1513080057841462,
  height: 0.8896103896103895}
- {id: 3, label: LEG_B, length: 0.25553070456581334, volume: 0.2346522939397923, height: 0.26909090909090905}
- {id: 4, label: BODY, length: 0.012408185353840586, volume: 0.013408702510845274,
  height: 0.7662337662337662}
- {id: 5, label: LEG_A, length: 0.23883495627503856, volume: 0.2295254370974103, height: 0.35521235521235517}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
