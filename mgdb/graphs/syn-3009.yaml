id: syn-3009
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.19577722745644927, volume: 0.15514032606268147,
  height: 0.23956894169660106}
- {id: 1, label: ARM_B, length: 0.17660590057293563, volume: 0.18327998213355168,
  height: 0.7560296846011132}
- {id: 2, label: LEG_A, length: 0.03890419733832665, volume: 0.02836298667460731,
  height: 0.487012987012987}
- {id: 3, label: LOWBODY, length: 0.022009740146769572, volume: 0.01600535993448969,
  height: 0.557977736549165}
- {id: 4, label: HEAD, length: 0.07404710893718643, volume: 0.11360083376758728, height: 0.932282003710575}
- {id: 5, label: BODY, length: 0.08876857063319077, volume: 0.14248492518424774, height: 0.7263996507693987}
- {id: 6, label: ARM_A, length: 0.1811446149189026, volume: 0.17784560410928313, height: 0.7852777474626214}
- {id: 7, label: LEG_A, length: 0.22274263999623917, volume: 0.18327998213355168,
  height: 0.28002742599015895}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
