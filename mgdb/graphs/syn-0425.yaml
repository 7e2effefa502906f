id: syn-0425
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1707706954052399, volume: 0.08697562047001978, height: 0.9264840182648405}
- {id: 1, label: LEG_B, length: 0.24049782245946513, volume: 0.23720623764550847,
  height: 0.26836861768368603}
- {id: 2, label: LOWBODY, length: 0.0786570221139804, volume: 0.2218317592795959,
  height: 0.6643835616438356}
- {id: 3, label: BODY, length: 0.01874466431876292, volume: 0.01658247309466286, height: 0.7876712328767123}
- {id: 4, label: HEAD, length: 0.08436762056862558, volume: 0.12200746760377773, height: 0.9041095890410958}
- {id: 5, label: LEG_A, length: 0.22561867409799102, volume: 0.2150230617175489, height: 0.28114807566862354}
- {id: 6, label: ARM_A, length: 0.18134350103593513, volume: 0.10037338018888645,
  height: 0.7882938978829388}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
