id: syn-2972
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18820406532378417, volume: 0.10558722919042189,
  height: 0.6755357142857142}
- {id: 1, label: HEAD, length: 0.08815864776687629, volume: 0.12276700874192321, height: 0.8996323529411764}
- {id: 2, label: BODY, length: 0.08071461649949019, volume: 0.1703534777651083, height: 0.6936197916666668}
- {id: 3, label: ARM_A, length: 0.19218276098400597, volume: 0.09752945648042569,
  height: 0.8620065789473684}
- {id: 4, label: LEG_B, length: 0.24559806045340243, volume: 0.27305207145572025,
  height: 0.27704248366013073}
- {id: 5, label: LEG_A, length: 0.2051418489724409, volume: 0.23071075636640057, height: 0.4586382113821137}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
