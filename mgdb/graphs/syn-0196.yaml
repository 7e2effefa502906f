id: syn-0196
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.20665760299485966, volume: 0.10460187708144111,
  height: 0.7437491903096256}
- {id: 1, label: LEG_B, length: 0.29451697800335175, volume: 0.24977293369663942,
  height: 0.2673334848829279}
- {id: 2, label: BODY_ARM, length: 0.0934055884695257, volume: 0.2079170451105056,
  height: 0.6691209281570728}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11090285252891108, volume: 0.1974719951559189,
  height: 0.8967871485943775}
- {id: 4, label: LEG_A, length: 0.2945169780033518, volume: 0.24023614895549503, height: 0.26710616049102065}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
