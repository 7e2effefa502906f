id: syn-0090
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1730298773351761, volume: 0.09195088676671215, height: 0.8409813721035891}
- {id: 1, label: LEG_B, length: 0.24455985849117592, volume: 0.23465211459754437,
  height: 0.24759669125866307}
- {id: 2, label: BODY, length: 0.08054332738409808, volume: 0.2173260572987722, height: 0.6270539906103286}
- {id: 3, label: HEAD, length: 0.08971370986420835, volume: 0.11828103683492498, height: 0.8794992175273866}
- {id: 4, label: LEG_A, length: 0.239535918222158, volume: 0.24965893587994545, height: 0.2856380708493385}
- {id: 5, label: ARM_A, length: 0.17261730870318356, volume: 0.08813096862210096,
  height: 0.8409813721035893}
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
