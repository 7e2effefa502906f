id: syn-1711
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17651244508214411, volume: 0.09384218289085548,
  height: 0.7094594594594597}
- {id: 1, label: HEAD, length: 0.0785113970716536, volume: 0.11108038348082597, height: 0.9111969111969112}
- {id: 2, label: LEG_B, length: 0.24258941269196238, volume: 0.2336836283185841, height: 0.2596319723979298}
- {id: 3, label: BODY, length: 0.10477077021315767, volume: 0.20722713864306788, height: 0.6877667140825036}
- {id: 4, label: ARM_A, length: 0.1463499938677083, volume: 0.09835914454277288, height: 0.8023648648648649}
- {id: 5, label: LEG_A, length: 0.25126598107337383, volume: 0.25580752212389385,
  height: 0.27937720329024684}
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
