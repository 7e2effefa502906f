id: syn-4381
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1050
nodes:
- {id: 0, label: ARM_A, length: 0.16233944714233522, volume: 0.0996940336562978, height: 0.7207977207977209}
- {id: 1, label: BODY_LEGS, length: 0.17042923216279515, volume: 0.44760326364099945,
  height: 0.6024262475875379}
- {id: 2, label: BODY, length: 0.024640976661060725, volume: 0.02141764405915349,
  height: 0.8205128205128205}
- {id: 3, label: HEAD, length: 0.07809343441988106, volume: 0.10109637939826617, height: 0.9230769230769229}
- {id: 4, label: LEG_A, length: 0.1898435605548898, volume: 0.11091279959204486, height: 0.18841126194067367}
- {id: 5, label: ARM_B, length: 0.1631131741907283, volume: 0.08873023967363589, height: 0.9345238095238095}
- {id: 6, label: LEG_B, length: 0.2115401748683096, volume: 0.13054563997960222, height: 0.1835296835296835}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
