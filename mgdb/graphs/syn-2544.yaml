id: syn-2544
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16265259027141651, volume: 0.10487009571894394,
  height: 0.7213991769547324}
- {id: 1, label: LEG_B, length: 0.2468380758330118, volume: 0.2464499842221521, height: 0.29629629629629634}
- {id: 2, label: BODY, length: 0.07922757688693974, volume: 0.19438308614704955, height: 0.6975308641975309}
- {id: 3, label: UNLABELED, length: 0.01258745690850872, volume: 0.00694225307668034,
  height: 0.8148148148148149}
- {id: 4, label: HEAD, length: 0.06429652749088886, volume: 0.10434416745555908, height: 0.9135802469135804}
- {id: 5, label: LEG_A, length: 0.25759889222388804, volume: 0.25728410644788047,
  height: 0.28697880270207304}
- {id: 6, label: ARM_A, length: 0.17679888038534614, volume: 0.08572630693173451,
  height: 0.7061728395061728}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
