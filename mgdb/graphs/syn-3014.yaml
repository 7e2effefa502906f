id: syn-3014
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18731251298569837, volume: 0.09753709422309256,
  height: 0.8454388984509467}
- {id: 1, label: LEG_B, length: 0.15900106238495526, volume: 0.07802967537847406,
  height: 0.16279403327596098}
- {id: 2, label: BODY_LEGS, length: 0.21970855827843658, volume: 0.5318219477291557,
  height: 0.5660591082277828}
- {id: 3, label: BODY, length: 0.0217075526958608, volume: 0.015364916773367477, height: 0.8142570281124499}
- {id: 4, label: HEAD, length: 0.07291345050345939, volume: 0.10717782631618589, height: 0.9150447945628669}
- {id: 5, label: LEG_A, length: 0.15793973943892944, volume: 0.08013858552383822,
  height: 0.16341226976873005}
- {id: 6, label: ARM_A, length: 0.1814171237126602, volume: 0.08992995405588612, height: 0.9304718875502009}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
