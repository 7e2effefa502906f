id: syn-2575
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16149308212971694, volume: 0.09352362417558654,
  height: 0.6744572158365262}
- {id: 1, label: BODY, length: 0.015045069716087532, volume: 0.011028219266947777,
  height: 0.7123456790123456}
- {id: 2, label: HEAD, length: 0.07331126818002015, volume: 0.11179586982376473, height: 0.8050264550264551}
- {id: 3, label: LOWBODY, length: 0.07614969537360695, volume: 0.19526435290301652,
  height: 0.6106753812636164}
- {id: 4, label: LEG_B, length: 0.2620129066421988, volume: 0.25375716293653366, height: 0.2363382250174703}
- {id: 5, label: ARM_A, length: 0.1662561690508788, volume: 0.08606335820088658, height: 0.8390681003584228}
- {id: 6, label: LEG_A, length: 0.24573180890749086, volume: 0.2485674126932641, height: 0.24633408919123206}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
