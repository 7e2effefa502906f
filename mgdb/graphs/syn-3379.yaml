id: syn-3379
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.25645610066691277, volume: 0.2304284465170504,
  height: 0.8973171889838556}
- {id: 1, label: BODY, length: 0.08548994051441987, volume: 0.19405421160011657, height: 0.6736968449931415}
- {id: 2, label: ARM_A, length: 0.17825184102190567, volume: 0.12153890993879336,
  height: 0.9106808829031051}
- {id: 3, label: LEG_B, length: 0.23788093706478472, volume: 0.23829787234042552,
  height: 0.2568850902184235}
- {id: 4, label: LEG_A, length: 0.24192118073197696, volume: 0.2156805596036141, height: 0.28395061728395066}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
