id: syn-0933
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.2004927205220342, volume: 0.10398836015063333, height: 0.7903645833333334}
- {id: 1, label: BODY, length: 0.0910709696060023, volume: 0.2726805888394385, height: 0.6535087719298246}
- {id: 2, label: LEG_B, length: 0.22028992980242162, volume: 0.20035946593632314,
  height: 0.2731481481481481}
- {id: 3, label: HEAD, length: 0.07879826682832308, volume: 0.1200787401574803, height: 0.901851851851852}
- {id: 4, label: ARM_A, length: 0.19011093490184072, volume: 0.09731256419034576,
  height: 0.7450716845878137}
- {id: 5, label: LEG_A, length: 0.21923717833937814, volume: 0.20558028072577883,
  height: 0.2572916666666667}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
