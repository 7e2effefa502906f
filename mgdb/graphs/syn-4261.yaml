id: syn-4261
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_B, length: 0.16195931033563776, volume: 0.1121014310820989, height: 0.6743970315398886}
- {id: 1, label: BODY_LEGS, length: 0.1341983696514945, volume: 0.38927943760984174,
  height: 0.61004329004329}
- {id: 2, label: BODY, length: 0.024358159957333668, volume: 0.016695957820738135,
  height: 0.7878787878787878}
- {id: 3, label: HEAD, length: 0.08517619404551806, volume: 0.11235249811699723, height: 0.9088023088023087}
- {id: 4, label: LEG_B, length: 0.2103734927257966, volume: 0.14712528245041426, height: 0.22424242424242427}
- {id: 5, label: ARM_A, length: 0.1590928185208306, volume: 0.08624152648757216, height: 0.699047619047619}
- {id: 6, label: LEG_A, length: 0.22484165476338877, volume: 0.13620386643233742,
  height: 0.22090290661719234}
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
