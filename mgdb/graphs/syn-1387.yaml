id: syn-1387
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19461931175207253, volume: 0.09305289993626513,
  height: 0.7473684210526313}
- {id: 1, label: BODY_LEGS, length: 0.15234598792773854, volume: 0.397068196303378,
  height: 0.6246626180836707}
- {id: 2, label: UNLABELED, length: 0.013238669927717007, volume: 0.0034416826003824093,
  height: 0.8026315789473684}
- {id: 3, label: HEAD, length: 0.07864828448741772, volume: 0.1089866156787763, height: 0.9078947368421051}
- {id: 4, label: LEG_B, length: 0.21661666638122587, volume: 0.16711281070745698,
  height: 0.1961622807017544}
- {id: 5, label: ARM_A, length: 0.13583244409935666, volume: 0.0876991714467814, height: 0.6990131578947368}
- {id: 6, label: LEG_A, length: 0.20869863542447162, volume: 0.14263862332695984,
  height: 0.20085470085470084}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
