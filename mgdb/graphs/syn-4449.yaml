id: syn-4449
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: '13_39:30'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.13529216123829776, volume: 0.11050563933595237,
  height: 0.6380347593582886}
- {id: 1, label: HEAD, length: 0.08907482266748579, volume: 0.1613230262324167, height: 0.8955882352941176}
- {id: 2, label: BODY, length: 0.07664816837142469, volume: 0.14053985553161832, height: 0.6634615384615383}
- {id: 3, label: LEG_B, length: 0.24833578622730781, volume: 0.24559624889114182,
  height: 0.27415966386554613}
- {id: 4, label: LEG_A, length: 0.06527444651435536, volume: 0.10721074641997214,
  height: 0.5098039215686273}
- {id: 5, label: ARM_A, length: 0.13240898221636002, volume: 0.10999873273349386,
  height: 0.6436741363211949}
- {id: 6, label: LEG_B, length: 0.1973051048679627, volume: 0.11202635914332786, height: 0.20840760546642897}
- {id: 7, label: LEG_A, length: 0.030724997060938238, volume: 0.010264858699784567,
  height: 0.4754901960784314}
- {id: 8, label: UNLABELED, length: 0.024935530835867768, volume: 0.0025345330122924854,
  height: 0.4656862745098039}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
