id: syn-0055
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18726377889898327, volume: 0.09644268774703559,
  height: 0.6887096774193548}
- {id: 1, label: HEAD, length: 0.0720447107051827, volume: 0.10608695652173916, height: 0.9137362637362639}
- {id: 2, label: BODY, length: 0.08970001621583111, volume: 0.21106719367588936, height: 0.7004201680672271}
- {id: 3, label: ARM_A, length: 0.1605898938550721, volume: 0.09185770750988144, height: 0.8662561576354679}
- {id: 4, label: LEG_B, length: 0.25405236896294586, volume: 0.2580237154150198, height: 0.26739130434782604}
- {id: 5, label: LEG_A, length: 0.23634923136198482, volume: 0.2365217391304348, height: 0.4506802721088435}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
