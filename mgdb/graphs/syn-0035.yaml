id: syn-0035
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16199207155219378, volume: 0.09118300031715827,
  height: 0.8273809523809522}
- {id: 1, label: LEG_B, length: 0.24456076135957183, volume: 0.25784966698382494,
  height: 0.24999999999999997}
- {id: 2, label: BODY, length: 0.07678258689684321, volume: 0.1917221693625119, height: 0.5841269841269842}
- {id: 3, label: HEAD, length: 0.07865622264785027, volume: 0.12274024738344434, height: 0.7730158730158732}
- {id: 4, label: LEG_A, length: 0.251619359889983, volume: 0.2404059625753251, height: 0.23994708994708985}
- {id: 5, label: ARM_A, length: 0.1863889976535578, volume: 0.0960989533777355, height: 0.8444700460829493}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
