id: syn-3008
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.18311900444684587, volume: 0.15966754155730534,
  height: 0.7400075414781297}
- {id: 1, label: LEG_B, length: 0.2315006882476317, volume: 0.19116360454943132, height: 0.29072649572649567}
- {id: 2, label: LOWBODY, length: 0.0737017095743127, volume: 0.13728492271799358,
  height: 0.7110805860805859}
- {id: 3, label: BODY, length: 0.014162834051417977, volume: 0.015383493729950423,
  height: 0.8205128205128204}
- {id: 4, label: HEAD, length: 0.08033451948575035, volume: 0.11811023622047244, height: 0.9273504273504273}
- {id: 5, label: LEG_A, length: 0.22038781181187736, volume: 0.20610965296004666,
  height: 0.28970085470085466}
- {id: 6, label: ARM_A, length: 0.1967934323821641, volume: 0.17228054826480024, height: 0.7888551506972559}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
