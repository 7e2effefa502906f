id: syn-0055
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17724672664685806, volume: 0.10488789622884633,
  height: 0.7358121330724071}
- {id: 1, label: LEG_B, length: 0.24604043840371434, volume: 0.2516106863671506, height: 0.26348003497522576}
- {id: 2, label: BODY, length: 0.07528443517470562, volume: 0.1810840993041835, height: 0.6789383561643836}
- {id: 3, label: HEAD, length: 0.08133565069965491, volume: 0.11914783953268619, height: 0.9092465753424657}
- {id: 4, label: LEG_A, length: 0.24284602242820905, volume: 0.24035735761532515,
  height: 0.26348003497522576}
- {id: 5, label: ARM_A, length: 0.1772467266468581, volume: 0.10291212095180827, height: 0.7358121330724071}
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
