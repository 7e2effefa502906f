id: syn-2624
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17383993296994393, volume: 0.1153927364864865, height: 0.8822393822393821}
- {id: 1, label: BODY, length: 0.06640980826984144, volume: 0.1636402027027027, height: 0.666931216931217}
- {id: 2, label: LEG_B, length: 0.2425726611366123, volume: 0.25390625, height: 0.2759881730469966}
- {id: 3, label: HEAD, length: 0.08115731693611988, volume: 0.07369087837837839, height: 0.8683473389355743}
- {id: 4, label: ARM_A, length: 0.19719933186310357, volume: 0.13661317567567569,
  height: 0.9114774114774116}
- {id: 5, label: LEG_A, length: 0.2388209488243789, volume: 0.2567567567567568, height: 0.264450434261755}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
