id: syn-0887
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22036799666638454, volume: 0.22357794943820225,
  height: 0.42916666666666664}
- {id: 1, label: ARM_B, length: 0.11444730173468476, volume: 0.0938377808988764, height: 0.8852707749766575}
- {id: 2, label: BODY, length: 0.0710781929595933, volume: 0.14299508426966293, height: 0.727766106442577}
- {id: 3, label: HEAD, length: 0.12157792786654861, volume: 0.17055828651685395, height: 0.9451593137254902}
- {id: 4, label: LEG_A, length: 0.23238950208432455, volume: 0.2708040730337079, height: 0.3089375284997719}
- {id: 5, label: ARM_A, length: 0.16883150601095717, volume: 0.09392556179775281,
  height: 0.8807444852941176}
- {id: 6, label: UNLABELED, length: 0.020944827257959455, volume: 0.0026334269662921348,
  height: 0.9289215686274511}
- {id: 7, label: UNLABELED, length: 0.026507595007151795, volume: 0.000351123595505618,
  height: 0.9352941176470589}
- {id: 8, label: UNLABELED, length: 0.023855150412395856, volume: 0.0013167134831460674,
  height: 0.9473039215686275}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [6, 7]
- [6, 8]
