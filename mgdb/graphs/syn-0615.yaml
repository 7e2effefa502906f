id: syn-0615
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1924539584167862, volume: 0.13416934857396515, height: 0.9054166666666666}
- {id: 1, label: LEG_B, length: 0.21957700797230817, volume: 0.23338142270558204,
  height: 0.3929129129129129}
- {id: 2, label: BODY, length: 0.0689998800302241, volume: 0.1693485739651537, height: 0.6603174603174602}
- {id: 3, label: HEAD, length: 0.07863198180123628, volume: 0.07979136610809011, height: 0.8657777777777779}
- {id: 4, label: LEG_A, length: 0.24788321336265912, volume: 0.2560204194872933, height: 0.25626477541371145}
- {id: 5, label: ARM_A, length: 0.19245395841678617, volume: 0.12728886915991566,
  height: 0.9054166666666666}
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
