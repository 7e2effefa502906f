id: syn-4160
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 630
nodes:
- {id: 0, label: LOWARM_A, length: 0.01894373704066009, volume: 0.010961941125754403,
  height: 0.6546052631578948}
- {id: 1, label: UNLABELED, length: 0.06382899088165302, volume: 0.009114422958492425,
  height: 0.5789473684210525}
- {id: 2, label: UNLABELED, length: 0.027991119038691035, volume: 0.00899125508067496,
  height: 0.6710526315789473}
- {id: 3, label: ARM_A, length: 0.11500551785785502, volume: 0.1072792215790122, height: 0.7454769736842105}
- {id: 4, label: ARM_B, length: 0.07183098051619138, volume: 0.0984111343761547, height: 0.7492690058479532}
- {id: 5, label: LEG_B, length: 0.22617083399064833, volume: 0.17009483926591945,
  height: 0.25050125313283206}
- {id: 6, label: HEAD, length: 0.0878465491074616, volume: 0.12526173174036212, height: 0.9065789473684209}
- {id: 7, label: BODY, length: 0.13679539425557952, volume: 0.29880527158517056, height: 0.6320556826849731}
- {id: 8, label: LEG_A, length: 0.25158687731125995, volume: 0.17108018228845917,
  height: 0.22582096266306795}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
