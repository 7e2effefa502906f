id: syn-0003
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16643825199610532, volume: 0.09849074218142213,
  height: 0.7494802494802495}
- {id: 1, label: LEG_B, length: 0.25526320141426323, volume: 0.2520616150614595, height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.07888261833057333, volume: 0.21145168819044657, height: 0.6764705882352942}
- {id: 3, label: HEAD, length: 0.0762939969913034, volume: 0.1023805819200249, height: 0.9045045045045047}
- {id: 4, label: LEG_A, length: 0.2556939263421818, volume: 0.24008090866656298, height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.1674280049255728, volume: 0.09553446398008403, height: 0.7468814968814969}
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
