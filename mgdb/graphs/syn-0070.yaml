id: syn-0070
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16073017734178285, volume: 0.09102128972539342,
  height: 0.7032911392405062}
- {id: 1, label: HEAD, length: 0.07694099611389009, volume: 0.10506016661524223, height: 0.8344693281402141}
- {id: 2, label: BODY, length: 0.09132511403920042, volume: 0.22755322431348352, height: 0.6331595929511045}
- {id: 3, label: LEG_B, length: 0.24399045632505761, volume: 0.24375192841715523,
  height: 0.25958956655159177}
- {id: 4, label: ARM_A, length: 0.1789841482433929, volume: 0.10305461277383525, height: 0.8884200656352552}
- {id: 5, label: LEG_A, length: 0.24802910793667612, volume: 0.2295587781548905, height: 0.24285044538209083}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
