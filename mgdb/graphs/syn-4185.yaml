id: syn-4185
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.17802323784867666, volume: 0.08092864637985311,
  height: 0.9296874999999999}
- {id: 1, label: LEG_B, length: 0.20368364593551178, volume: 0.15556138509968523,
  height: 0.28361344537815125}
- {id: 2, label: HEAD, length: 0.07822349140610821, volume: 0.10519412381951732, height: 0.8897058823529412}
- {id: 3, label: BODY, length: 0.02006639198282392, volume: 0.023478488982161597,
  height: 0.7720588235294119}
- {id: 4, label: ARM_A, length: 0.19229106241726485, volume: 0.11490031479538301,
  height: 0.7175605536332181}
- {id: 5, label: LEG_A, length: 0.19873320233068523, volume: 0.17339979013641135,
  height: 0.20112456747404844}
- {id: 6, label: BODY_LEGS, length: 0.12897896807892936, volume: 0.34653725078698844,
  height: 0.5955882352941176}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
