id: syn-0091
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.12935684760130015, volume: 0.08648566198901769,
  height: 0.8245270711024136}
- {id: 1, label: BODY, length: 0.08226688233216008, volume: 0.19066503965832826, height: 0.6721461187214613}
- {id: 2, label: HEAD_UPARM, length: 0.08324119603323563, volume: 0.15070164734594266,
  height: 0.896404109589041}
- {id: 3, label: LEG_B, length: 0.25680205006540235, volume: 0.23108602806589384,
  height: 0.2692078618225134}
- {id: 4, label: ARM_A, length: 0.19472945131758473, volume: 0.11028065893837706,
  height: 0.8675799086757993}
- {id: 5, label: LEG_A, length: 0.25360357265031713, volume: 0.23078096400244053,
  height: 0.33417447728911315}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
