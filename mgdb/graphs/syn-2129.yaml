id: syn-2129
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.08509603752951815, volume: 0.09927414033286898,
  height: 0.6266666666666666}
- {id: 1, label: LEG_B, length: 0.2430954536975635, volume: 0.22340347532810326, height: 0.2980357142857143}
- {id: 2, label: BODY, length: 0.030867883433562816, volume: 0.029987535743089672,
  height: 0.5916666666666667}
- {id: 3, label: BODY_UPARM, length: 0.05982143918441906, volume: 0.10433316225529732,
  height: 0.7071428571428572}
- {id: 4, label: LEG_A, length: 0.23051457650335583, volume: 0.17831219297602466,
  height: 0.25255102040816324}
- {id: 5, label: UNLABELED, length: 0.013316043263830622, volume: 0.002492851382066134,
  height: 0.5595238095238094}
- {id: 6, label: HEAD_UPARM, length: 0.08433772219199048, volume: 0.17142019209619472,
  height: 0.8928571428571429}
- {id: 7, label: LOWARM_A, length: 0.06025385959559894, volume: 0.04523792066867073,
  height: 0.6314285714285715}
- {id: 8, label: LOWARM_B, length: 0.11331233177956203, volume: 0.05242319818168488,
  height: 0.5748299319727891}
- {id: 9, label: ARM_A, length: 0.07938465282059849, volume: 0.09311533103599971,
  height: 0.7602040816326531}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 9]
- [4, 5]
- [5, 7]
- [5, 8]
- [6, 9]
- [7, 8]
- [7, 9]
- [8, 9]
