id: syn-0924
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1816202698383637, volume: 0.17058222676200202, height: 0.7530679933665011}
- {id: 1, label: LEG_B, length: 0.22169870191432417, volume: 0.189819543752128, height: 0.29887149617764835}
- {id: 2, label: UNLABELED, length: 0.014029636468762478, volume: 0.007745999319033027,
  height: 0.6169154228855722}
- {id: 3, label: BODY, length: 0.024620246356630297, volume: 0.027408920667347635,
  height: 0.8432835820895522}
- {id: 4, label: LOWBODY, length: 0.07218859817917085, volume: 0.11321075927817502,
  height: 0.7308909995477161}
- {id: 5, label: LEG_A, length: 0.23098258093800783, volume: 0.19356486210418797,
  height: 0.2784938941655359}
- {id: 6, label: HEAD, length: 0.06214998270272005, volume: 0.11508341845420497, height: 0.9407960199004975}
- {id: 7, label: ARM_A, length: 0.19270998360202046, volume: 0.18258426966292135,
  height: 0.8032418552399295}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 7]
- [6, 7]
