id: syn-2962
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24133760636844412, volume: 0.25940079486395595,
  height: 0.2880503144654088}
- {id: 1, label: ARM_B, length: 0.19087228484634142, volume: 0.10738306328339955,
  height: 0.8554526748971193}
- {id: 2, label: LOWBODY, length: 0.0737699308539023, volume: 0.16592785081014977,
  height: 0.6393518518518518}
- {id: 3, label: LEG_A, length: 0.23113161268836024, volume: 0.2317334148578416, height: 0.2904761904761905}
- {id: 4, label: BODY, length: 0.014829375018940497, volume: 0.020712320391317637,
  height: 0.7432098765432097}
- {id: 5, label: HEAD, length: 0.0891425479249243, volume: 0.12801895444818098, height: 0.8499999999999999}
- {id: 6, label: ARM_A, length: 0.15891664229908703, volume: 0.08682360134515439,
  height: 0.6878136200716847}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
