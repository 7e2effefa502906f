id: syn-0010
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17813380571454626, volume: 0.0983004134129536, height: 0.8058542413381126}
- {id: 1, label: LEG_B, length: 0.22958359636392947, volume: 0.27162762210993724,
  height: 0.2592592592592592}
- {id: 2, label: LOWBODY, length: 0.05405789429140575, volume: 0.052978104425049764,
  height: 0.6346801346801346}
- {id: 3, label: LOWBODY, length: 0.047724618026890854, volume: 0.10947787475118664,
  height: 0.5833333333333331}
- {id: 4, label: UNLABELED, length: 0.010811578858281136, volume: 0.0065839840759454905,
  height: 0.685185185185185}
- {id: 5, label: HEAD, length: 0.07895939703827241, volume: 0.11590874291838921, height: 0.8703703703703702}
- {id: 6, label: BODY, length: 0.014089923888585513, volume: 0.01408666360434849,
  height: 0.7222222222222221}
- {id: 7, label: LEG_A, length: 0.22630525133362508, volume: 0.25600979941815954,
  height: 0.2592592592592592}
- {id: 8, label: ARM_A, length: 0.16033393448446354, volume: 0.07502679528403002,
  height: 0.8122605363984676}
edges:
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [4, 6]
- [5, 6]
- [5, 8]
- [6, 8]
