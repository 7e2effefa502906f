id: syn-1766
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.26144374535728676, volume: 0.21696086672270476,
  height: 0.27165570175438597}
- {id: 1, label: LOWBODY, length: 0.08469722237099217, volume: 0.18819463902120107,
  height: 0.6710526315789472}
- {id: 2, label: LEG_A, length: 0.24945005179762356, volume: 0.25469319137013163,
  height: 0.34082156611039793}
- {id: 3, label: ARM_B, length: 0.14365517448280513, volume: 0.10815354441019892,
  height: 0.7945344129554656}
- {id: 4, label: BODY, length: 0.014636140341820864, volume: 0.010086859064163631,
  height: 0.7777777777777778}
- {id: 5, label: HEAD, length: 0.08715182301479482, volume: 0.1306621836181937, height: 0.9007675438596491}
- {id: 6, label: ARM_A, length: 0.15896584263467656, volume: 0.09124871579340618,
  height: 0.7472384665367122}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
