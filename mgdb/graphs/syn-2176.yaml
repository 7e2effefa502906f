id: syn-2176
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21339684413610024, volume: 0.21032906079004568,
  height: 0.25352526439482964}
- {id: 1, label: ARM_B, length: 0.16984930112218719, volume: 0.19421332733678132,
  height: 0.7148085585585585}
- {id: 2, label: UNLABELED, length: 0.011345872238108528, volume: 0.006071508882392624,
  height: 0.5563063063063063}
- {id: 3, label: LOWARM_B, length: 0.057496586851963995, volume: 0.08612547785023611,
  height: 0.6420795795795796}
- {id: 4, label: LEG_A, length: 0.2087525589329428, volume: 0.21332733678135068, height: 0.26550982800982814}
- {id: 5, label: LOWARM_A, length: 0.11141176707934881, volume: 0.06926017539914547,
  height: 0.6514127764127763}
- {id: 6, label: BODY, length: 0.017490924074267195, volume: 0.018214526647177872,
  height: 0.7488738738738737}
- {id: 7, label: UNLABELED, length: 0.01191750047792873, volume: 0.004872198485870624,
  height: 0.7837837837837838}
- {id: 8, label: HEAD, length: 0.07611880593917796, volume: 0.11813207405741698, height: 0.8986486486486486}
- {id: 9, label: LOWBODY, length: 0.06301027123729319, volume: 0.028108837418484366,
  height: 0.7432432432432432}
- {id: 10, label: ARM_A, length: 0.05920956791068139, volume: 0.05134547635109811,
  height: 0.8097713097713097}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 9]
- [5, 10]
- [6, 7]
- [6, 9]
- [7, 8]
- [7, 9]
- [7, 10]
- [8, 10]
- [9, 10]
