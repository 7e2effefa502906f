id: syn-0031
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.179986309970717, volume: 0.09542927733168624, height: 0.6809772296015181}
- {id: 1, label: HEAD, length: 0.07553952410695007, volume: 0.1125694873378629, height: 0.9038865546218486}
- {id: 2, label: LEG_B, length: 0.26286247488082637, volume: 0.2391908585546634, height: 0.24832887700534748}
- {id: 3, label: BODY, length: 0.09184488298696086, volume: 0.22266831377393456, height: 0.6769031141868511}
- {id: 4, label: ARM_A, length: 0.1548175088449691, volume: 0.09079678814082769, height: 0.7859162895927602}
- {id: 5, label: LEG_A, length: 0.2349492992095766, volume: 0.23934527486102536, height: 0.2863970588235294}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
