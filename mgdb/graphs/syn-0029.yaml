id: syn-0029
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16375575166182055, volume: 0.08794635895836582,
  height: 0.6829760795278036}
- {id: 1, label: LEG_B, length: 0.23459668852875892, volume: 0.23717448931857169,
  height: 0.28388853970249306}
- {id: 2, label: LOWBODY, length: 0.07593126332122321, volume: 0.2080149695930142,
  height: 0.6756756756756757}
- {id: 3, label: BODY, length: 0.017046021539587206, volume: 0.021206923436769064,
  height: 0.7972972972972973}
- {id: 4, label: LEG_A, length: 0.23379286681371472, volume: 0.25167628255106816,
  height: 0.266842929886408}
- {id: 5, label: HEAD, length: 0.06715813796540743, volume: 0.10431935131763606, height: 0.9115186615186613}
- {id: 6, label: ARM_A, length: 0.16831271056803093, volume: 0.08825822547949479,
  height: 0.8246349798073935}
- {id: 7, label: UNLABELED, length: 0.01270535430281417, volume: 0.0007796663028223922,
  height: 0.8048048048048048}
- {id: 8, label: UNLABELED, length: 0.026701205298642807, volume: 0.0006237330422579137,
  height: 0.7927927927927928}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
