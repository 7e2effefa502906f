id: syn-2938
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1857478168005839, volume: 0.11106088004822182, height: 0.6110119047619047}
- {id: 1, label: BODY, length: 0.08731906603379931, volume: 0.19929174201326103, height: 0.5838815789473685}
- {id: 2, label: HEAD, length: 0.07987264176030794, volume: 0.11241711874623267, height: 0.775390625}
- {id: 3, label: ARM_A, length: 0.17792040146902466, volume: 0.0935051235684147, height: 0.8575367647058824}
- {id: 4, label: LEG_B, length: 0.2345700369681421, volume: 0.24465039180229053, height: 0.2311320754716981}
- {id: 5, label: LEG_A, length: 0.2345700369681421, volume: 0.23907474382157926, height: 0.23093553459119495}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
