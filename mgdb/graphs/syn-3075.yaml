id: syn-3075
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.03176572535109378, volume: 0.0024121815166591285,
  height: 0.9207317073170732}
- {id: 1, label: ARM_B, length: 0.1946077811246372, volume: 0.08955223880597014, height: 0.8710256968641116}
- {id: 2, label: UNLABELED, length: 0.022418890281986615, volume: 0.0010553294135383685,
  height: 0.9146341463414634}
- {id: 3, label: BODY, length: 0.0833926566074035, volume: 0.037841097542590074, height: 0.7751588440254151}
- {id: 4, label: BODY_LEGS, length: 0.32386141459005513, volume: 0.6612392582541836,
  height: 0.36671133744304474}
- {id: 5, label: HEAD, length: 0.0973160426225212, volume: 0.11601085481682495, height: 0.8953735965931088}
- {id: 6, label: ARM_A, length: 0.1978356356813239, volume: 0.08932609678878335, height: 0.8723471650300919}
- {id: 7, label: UNLABELED, length: 0.019165644438620642, volume: 0.0006784260515603799,
  height: 0.9146341463414634}
- {id: 8, label: UNLABELED, length: 0.029636209302358142, volume: 0.001884516809889944,
  height: 0.9166666666666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
