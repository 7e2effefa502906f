id: syn-3896
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1740
nodes:
- {id: 0, label: LEG_B, length: 0.2424007631120296, volume: 0.2514564422165018, height: 0.2457719585379159}
- {id: 1, label: LEG_A, length: 0.229095332028814, volume: 0.23628234656550604, height: 0.27392120075046905}
- {id: 2, label: BODY, length: 0.09110982991350186, volume: 0.2140631350765479, height: 0.6293363499245852}
- {id: 3, label: HEAD, length: 0.10111351976133466, volume: 0.11746375829833355, height: 0.8641826923076923}
- {id: 4, label: ARM_A, length: 0.17344489022922824, volume: 0.0926703698685815, height: 0.8577872744539411}
- {id: 5, label: ARM_B, length: 0.16283566495509166, volume: 0.0880639479745292, height: 0.8541025641025641}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
