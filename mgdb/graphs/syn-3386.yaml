id: syn-3386
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02202453353070569, volume: 0.0007262164124909223,
  height: 0.8402777777777778}
- {id: 1, label: ARM_B, length: 0.19785665901798058, volume: 0.1087509077705156, height: 0.8361823361823363}
- {id: 2, label: LEG_B, length: 0.13962565240378044, volume: 0.07383200193657709,
  height: 0.14980158730158732}
- {id: 3, label: BODY_LEGS, length: 0.1992874175771438, volume: 0.5025417574437181,
  height: 0.5357142857142857}
- {id: 4, label: BODY, length: 0.025276278516797583, volume: 0.03286129266521423,
  height: 0.7849206349206349}
- {id: 5, label: LEG_A, length: 0.14111033064328796, volume: 0.07661583151779229,
  height: 0.15975896531452088}
- {id: 6, label: HEAD, length: 0.07587346426740517, volume: 0.11601307189542483, height: 0.8988095238095238}
- {id: 7, label: ARM_A, length: 0.19894566404289882, volume: 0.08865892035826675,
  height: 0.9325396825396826}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
