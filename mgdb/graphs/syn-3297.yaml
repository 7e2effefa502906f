id: syn-3297
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18375726687863686, volume: 0.11068588171978712,
  height: 0.7248995983935742}
- {id: 1, label: LEG_B, length: 0.23661027365512566, volume: 0.24654667224780244,
  height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.06786057761476921, volume: 0.1682712431979908, height: 0.6633593196314671}
- {id: 3, label: HEAD, length: 0.08861792666107952, volume: 0.12689110805477485, height: 0.8909321496512366}
- {id: 4, label: LEG_A, length: 0.23624343520626676, volume: 0.2374573940082521, height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.18691051998412186, volume: 0.1101477007713927, height: 0.7248995983935742}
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
