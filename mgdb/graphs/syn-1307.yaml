id: syn-1307
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24601370577727782, volume: 0.24917309812568914,
  height: 0.2995169082125604}
- {id: 1, label: ARM_B, length: 0.1910578476980403, volume: 0.10377618522601985, height: 0.8709795321637427}
- {id: 2, label: BODY, length: 0.07677268917863571, volume: 0.19942116868798238, height: 0.7161458333333334}
- {id: 3, label: HEAD, length: 0.06836219369328334, volume: 0.11535281146637268, height: 0.9284188034188036}
- {id: 4, label: LEG_A, length: 0.223871383456046, volume: 0.2377342888643881, height: 0.29373522458628837}
- {id: 5, label: ARM_A, length: 0.19392218019671692, volume: 0.09454244762954797,
  height: 0.9043209876543213}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
