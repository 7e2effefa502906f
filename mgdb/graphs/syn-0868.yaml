id: syn-0868
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16936215903203772, volume: 0.08445098208877737,
  height: 0.9286726499763818}
- {id: 1, label: BODY, length: 0.027223124065995027, volume: 0.04127368694297828,
  height: 0.7945205479452054}
- {id: 2, label: LEG_B, length: 0.23747762711799422, volume: 0.22687548671800642,
  height: 0.29486301369863016}
- {id: 3, label: HEAD, length: 0.07345363052727157, volume: 0.13281993596954228, height: 0.9109589041095889}
- {id: 4, label: LOWBODY, length: 0.08489289895319706, volume: 0.19451414727005278,
  height: 0.6643835616438356}
- {id: 5, label: LEG_A, length: 0.23357549102490427, volume: 0.23535519598511728,
  height: 0.2621004566210045}
- {id: 6, label: ARM_A, length: 0.12378260170055608, volume: 0.08116293155663235,
  height: 0.787345075016308}
- {id: 7, label: UNLABELED, length: 0.018892066553343658, volume: 0.000865276455827637,
  height: 0.773972602739726}
- {id: 8, label: UNLABELED, length: 0.03134040102470049, volume: 0.002682357013065675,
  height: 0.7442922374429224}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
