id: syn-4104
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_B, length: 0.18719083159433383, volume: 0.09038812190674654,
  height: 0.8416225749559083}
- {id: 1, label: BODY, length: 0.09887439702399202, volume: 0.20018233915082054, height: 0.6661825223916727}
- {id: 2, label: UNLABELED, length: 0.015405962912810165, volume: 0.009116957541026309,
  height: 0.7791495198902608}
- {id: 3, label: HEAD, length: 0.06829341379160525, volume: 0.10002604845011723, height: 0.8759100981323205}
- {id: 4, label: BODY_LEGS, length: 0.10381261116665054, volume: 0.26751758270382914,
  height: 0.4384773662551441}
- {id: 5, label: LEG_B, length: 0.16583838895677724, volume: 0.10718937223235218,
  height: 0.14018319394663475}
- {id: 6, label: ARM_A, length: 0.18759374745564936, volume: 0.13427976035425893,
  height: 0.701508916323731}
- {id: 7, label: LEG_A, length: 0.17299064709818168, volume: 0.09129981766084919,
  height: 0.16181657848324515}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
