id: syn-0519
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17752686150914807, volume: 0.10558307068887889,
  height: 0.8333333333333333}
- {id: 1, label: LEG_B, length: 0.2385562514503504, volume: 0.22377307519135523, height: 0.2380952380952381}
- {id: 2, label: BODY, length: 0.0813406142016544, volume: 0.20902746510580822, height: 0.566220238095238}
- {id: 3, label: HEAD, length: 0.08071666408761155, volume: 0.11886537595677622, height: 0.7671130952380951}
- {id: 4, label: LEG_A, length: 0.24575240669011167, volume: 0.23874380909500229,
  height: 0.22883597883597873}
- {id: 5, label: ARM_A, length: 0.1761072020611239, volume: 0.1040072039621792, height: 0.8333333333333333}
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
