id: syn-1299
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15631393620292158, volume: 0.09658469945355191,
  height: 0.6276083467094703}
- {id: 1, label: BODY, length: 0.0995960371977216, volume: 0.2310109289617486, height: 0.5894714939658761}
- {id: 2, label: UNLABELED, length: 0.012168234676326523, volume: 0.006830601092896175,
  height: 0.6966292134831461}
- {id: 3, label: HEAD, length: 0.07900240751761252, volume: 0.10368852459016392, height: 0.7865168539325841}
- {id: 4, label: ARM_A, length: 0.16765292579501506, volume: 0.08907103825136611,
  height: 0.8588014981273406}
- {id: 5, label: LEG_B, length: 0.24705730596443531, volume: 0.24316939890710382,
  height: 0.22754719865474277}
- {id: 6, label: LEG_A, length: 0.2382091526459673, volume: 0.22964480874316937, height: 0.22222222222222218}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
