id: syn-3003
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1287750170433215, volume: 0.09497124317947207, height: 0.7847102696500289}
- {id: 1, label: LOWBODY, length: 0.05543731726212367, volume: 0.11532222386078751,
  height: 0.644578313253012}
- {id: 2, label: LEG_B, length: 0.23126234978446214, volume: 0.23978764194071672,
  height: 0.28359592215013896}
- {id: 3, label: BODY, length: 0.018796892346084084, volume: 0.020203509806813156,
  height: 0.7365461847389558}
- {id: 4, label: LEG_A, length: 0.22502213212885055, volume: 0.24030379000147473,
  height: 0.31982475355969325}
- {id: 5, label: LOWBODY, length: 0.09148782684795566, volume: 0.04814924052499632,
  height: 0.6731369924141009}
- {id: 6, label: UNLABELED, length: 0.012804567941551477, volume: 0.007152337413360862,
  height: 0.7817938420348061}
- {id: 7, label: HEAD, length: 0.08087581919929321, volume: 0.12844713169149094, height: 0.8975903614457832}
- {id: 8, label: ARM_A, length: 0.11507164519279854, volume: 0.09526618492847663,
  height: 0.7648929049531461}
- {id: 9, label: LOWARM_A, length: 0.04046643225355901, volume: 0.010396696652411148,
  height: 0.7050423917893798}
edges:
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
