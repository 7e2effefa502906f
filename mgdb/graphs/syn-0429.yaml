id: syn-0429
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.039587367975804914, volume: 0.002425311432036159,
  height: 0.6188271604938271}
- {id: 1, label: ARM_B, length: 0.15388031610172054, volume: 0.09139014441627162,
  height: 0.7706481481481481}
- {id: 2, label: LEG_B, length: 0.24317699660114248, volume: 0.25024804321464, height: 0.266358024691358}
- {id: 3, label: BODY, length: 0.07380762278092427, volume: 0.18862308455517582, height: 0.674045138888889}
- {id: 4, label: LEG_A, length: 0.24565420542145552, volume: 0.23823172748318813,
  height: 0.2727272727272727}
- {id: 5, label: HEAD, length: 0.08985838344458795, volume: 0.12457281446367544, height: 0.8953993055555556}
- {id: 6, label: ARM_A, length: 0.1540351076743642, volume: 0.10450887443501267, height: 0.7138310185185185}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
