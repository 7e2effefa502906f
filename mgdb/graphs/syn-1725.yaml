id: syn-1725
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13289886042721966, volume: 0.12300304737279527,
  height: 0.6757246376811595}
- {id: 1, label: UNLABELED, length: 0.042858415801834575, volume: 0.0020315818635146367,
  height: 0.5112433862433863}
- {id: 2, label: LEG_B, length: 0.23439444645392526, volume: 0.23076923076923075,
  height: 0.2894083107497742}
- {id: 3, label: LOWBODY, length: 0.0736956424727953, volume: 0.16843660541139532,
  height: 0.6458333333333333}
- {id: 4, label: LOWBODY, length: 0.017194458475751885, volume: 0.015052174716040263,
  height: 0.5277777777777777}
- {id: 5, label: LEG_A, length: 0.2265989337076564, volume: 0.1676055037399575, height: 0.2328703703703704}
- {id: 6, label: BODY, length: 0.02274529412302228, volume: 0.037122541324222, height: 0.7708333333333333}
- {id: 7, label: HEAD, length: 0.07373801451139056, volume: 0.13768584356819652, height: 0.9021604938271607}
- {id: 8, label: ARM_A, length: 0.17587593402640414, volume: 0.1182934712346477, height: 0.6123737373737375}
edges:
- [0, 1]
- [0, 3]
- [0, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
