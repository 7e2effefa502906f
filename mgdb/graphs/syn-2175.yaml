id: syn-2175
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17796460400979558, volume: 0.17959275340619854,
  height: 0.7793008048289738}
- {id: 1, label: UNLABELED, length: 0.014390460221194442, volume: 0.007785596646204522,
  height: 0.8435054773082943}
- {id: 2, label: HEAD, length: 0.07232397703814872, volume: 0.12419523880820482, height: 0.9354460093896715}
- {id: 3, label: LEG_B, length: 0.2156958808931074, volume: 0.18378499775415483, height: 0.27120864723223054}
- {id: 4, label: BODY, length: 0.07936261476751195, volume: 0.10570444677346909, height: 0.7323040808956301}
- {id: 5, label: LOWBODY, length: 0.02361134858562117, volume: 0.024928881569097172,
  height: 0.5950704225352113}
- {id: 6, label: LEG_A, length: 0.22253286458057128, volume: 0.18094026051804163,
  height: 0.2756539235412474}
- {id: 7, label: ARM_A, length: 0.19411824990404947, volume: 0.19306782452462945,
  height: 0.7882555751173708}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 4]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
