id: syn-0179
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17273025834725614, volume: 0.10527889935696128,
  height: 0.7446560435289545}
- {id: 1, label: LEG_B, length: 0.24568257199991103, volume: 0.246747420367878, height: 0.2673334848829279}
- {id: 2, label: BODY, length: 0.07591774462053583, volume: 0.1894721100643039, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.08725659468512967, volume: 0.11769104232092122, height: 0.9023462270133165}
- {id: 4, label: LEG_A, length: 0.2456825719999111, volume: 0.23710183938986096, height: 0.26710616049102065}
- {id: 5, label: ARM_A, length: 0.17273025834725614, volume: 0.10370868850007478,
  height: 0.7446560435289545}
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
