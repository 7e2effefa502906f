id: syn-2609
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21236983450128796, volume: 0.1877962085308057, height: 0.26328150307742143}
- {id: 1, label: ARM_B, length: 0.16943194474381895, volume: 0.12144549763033176,
  height: 0.678921568627451}
- {id: 2, label: LOWBODY, length: 0.017298500832896416, volume: 0.021623222748815167,
  height: 0.568121693121693}
- {id: 3, label: BODY, length: 0.016449188549920554, volume: 0.01046603475513428,
  height: 0.8088624338624338}
- {id: 4, label: HEAD, length: 0.07001198311199444, volume: 0.11838467614533965, height: 0.9161375661375661}
- {id: 5, label: LOWBODY, length: 0.07784798313987121, volume: 0.1337875197472354,
  height: 0.6897759103641458}
- {id: 6, label: LOWBODY, length: 0.09745404119874343, volume: 0.06101895734597156,
  height: 0.6951058201058201}
- {id: 7, label: LEG_A, length: 0.21884392530419042, volume: 0.20704976303317535,
  height: 0.2863475177304964}
- {id: 8, label: ARM_A, length: 0.1202925986172767, volume: 0.13842812006319116, height: 0.6956521739130437}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
