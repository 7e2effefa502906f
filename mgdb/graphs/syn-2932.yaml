id: syn-2932
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.024035293776549435, volume: 0.0017045875639220337,
  height: 0.6457831325301205}
- {id: 1, label: ARM_B, length: 0.16600555835735967, volume: 0.10123767879641296,
  height: 0.7550200803212852}
- {id: 2, label: LEG_B, length: 0.2320378735730454, volume: 0.2502779218854221, height: 0.2618164967562558}
- {id: 3, label: BODY, length: 0.07250658930145588, volume: 0.19247016971763137, height: 0.6693440428380188}
- {id: 4, label: HEAD, length: 0.08333595928463504, volume: 0.11279922922997111, height: 0.9023462270133165}
- {id: 5, label: LEG_A, length: 0.2320378735730454, volume: 0.2401245090046691, height: 0.26158480074142726}
- {id: 6, label: ARM_A, length: 0.16600555835735967, volume: 0.09975542874082859,
  height: 0.7550200803212851}
- {id: 7, label: UNLABELED, length: 0.02403529377654945, volume: 0.001630475061142815,
  height: 0.6457831325301205}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
