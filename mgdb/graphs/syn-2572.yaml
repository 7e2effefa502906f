id: syn-2572
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1510325104394769, volume: 0.07823721436343851, height: 0.8142857142857144}
- {id: 1, label: LEG_B, length: 0.24853209429985532, volume: 0.23634385201305766,
  height: 0.28103896103896103}
- {id: 2, label: HEAD, length: 0.07510895917444492, volume: 0.11697497279651796, height: 0.9239332096474951}
- {id: 3, label: BODY, length: 0.09591252705179516, volume: 0.22132752992383023, height: 0.7085137085137085}
- {id: 4, label: LEG_A, length: 0.24689594290744438, volume: 0.2514689880304679, height: 0.3044155844155844}
- {id: 5, label: ARM_A, length: 0.18251796612698343, volume: 0.0956474428726877, height: 0.8593073593073594}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
