id: syn-0178
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19060353951688933, volume: 0.10534967124925286,
  height: 0.8436536845054637}
- {id: 1, label: LEG_B, length: 0.2322650355492227, volume: 0.24708607292289303, height: 0.2673334848829279}
- {id: 2, label: BODY, length: 0.07177162592189056, volume: 0.1893305439330544, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.0824912239458853, volume: 0.11737895995218174, height: 0.9023462270133165}
- {id: 4, label: LEG_A, length: 0.2322650355492227, volume: 0.2371488344291692, height: 0.26710616049102065}
- {id: 5, label: ARM_A, length: 0.19060353951688935, volume: 0.1037059175134489, height: 0.8436536845054637}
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
