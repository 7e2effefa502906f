id: syn-2600
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16574743701458694, volume: 0.08249518510592768,
  height: 0.6212121212121213}
- {id: 1, label: BODY, length: 0.021214584720372597, volume: 0.024502460945859193,
  height: 0.7407407407407407}
- {id: 2, label: HEAD, length: 0.0807244864304814, volume: 0.11534346244382625, height: 0.8388888888888889}
- {id: 3, label: LOWBODY, length: 0.08886624431330778, volume: 0.2306869248876525,
  height: 0.6226120857699804}
- {id: 4, label: LEG_B, length: 0.2339948402472245, volume: 0.21913117911405952, height: 0.26319444444444445}
- {id: 5, label: ARM_A, length: 0.176927674050295, volume: 0.09897282259790285, height: 0.8747909199522104}
- {id: 6, label: LEG_A, length: 0.23252473322373163, volume: 0.22886796490477213,
  height: 0.2662131519274376}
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
