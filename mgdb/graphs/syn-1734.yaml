id: syn-1734
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15263221221157747, volume: 0.09638781476940489,
  height: 0.8723091976516635}
- {id: 1, label: LEG_B, length: 0.2209591047073983, volume: 0.24238423087805339, height: 0.4224831485105457}
- {id: 2, label: HEAD, length: 0.14190712189154586, volume: 0.15948316514194097, height: 0.9262381454162277}
- {id: 3, label: LOWBODY, length: 0.06437732578417106, volume: 0.15146656606620768,
  height: 0.6979276431331226}
- {id: 4, label: BODY, length: 0.011117264964589148, volume: 0.010091483542393661,
  height: 0.7945205479452054}
- {id: 5, label: ARM_A, length: 0.1696071823859272, volume: 0.10148071300575309, height: 0.8721461187214613}
- {id: 6, label: LEG_A, length: 0.23939978805479092, volume: 0.23870602659624635,
  height: 0.3014713343480466}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
