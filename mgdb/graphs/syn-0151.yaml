id: syn-0151
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17418616656884287, volume: 0.0919047619047619, height: 0.8118686868686869}
- {id: 1, label: LEG_B, length: 0.23675822742299754, volume: 0.2204761904761905, height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.0929890864496013, volume: 0.23380952380952383, height: 0.6535947712418301}
- {id: 3, label: HEAD, length: 0.07754298097700658, volume: 0.11095238095238096, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.24806079050631463, volume: 0.2525396825396825, height: 0.25966183574879215}
- {id: 5, label: ARM_A, length: 0.17046274807523717, volume: 0.09031746031746031,
  height: 0.8118686868686869}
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
