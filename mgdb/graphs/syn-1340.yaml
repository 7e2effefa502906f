id: syn-1340
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1725664145494097, volume: 0.09036536211155896, height: 0.7725843339050886}
- {id: 1, label: LOWBODY, length: 0.07671997667267902, volume: 0.051748797295540244,
  height: 0.6854136429608126}
- {id: 2, label: LOWBODY, length: 0.0540692435692245, volume: 0.10934858926017423,
  height: 0.6344339622641509}
- {id: 3, label: LEG_B, length: 0.2210059481536181, volume: 0.2665453127031595, height: 0.3170731707317073}
- {id: 4, label: BODY, length: 0.02646700387794915, volume: 0.03835652060850345, height: 0.7896226415094338}
- {id: 5, label: HEAD, length: 0.06703870516029282, volume: 0.10843843453387075, height: 0.9303338171262697}
- {id: 6, label: LEG_A, length: 0.22848153241553268, volume: 0.25783383175139774,
  height: 0.2729267222465993}
- {id: 7, label: ARM_A, length: 0.15365117560129404, volume: 0.07736315173579508,
  height: 0.8915094339622641}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
