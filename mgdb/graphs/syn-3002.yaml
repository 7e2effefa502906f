id: syn-3002
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14292557678460538, volume: 0.09550972648822582,
  height: 0.8153413654618474}
- {id: 1, label: BODY, length: 0.08714590771410789, volume: 0.19877139096094776, height: 0.6692324854975458}
- {id: 2, label: LEG_B, length: 0.23581366034988605, volume: 0.23504461020915604,
  height: 0.27891156462585037}
- {id: 3, label: HEAD_UPARM, length: 0.09285194296289988, volume: 0.1540880503144654,
  height: 0.9025513819985826}
- {id: 4, label: ARM_A, length: 0.11283026132824646, volume: 0.0920725464384964, height: 0.8340982979537198}
- {id: 5, label: UNLABELED, length: 0.02120284091165314, volume: 0.000585051923358198,
  height: 0.8965863453815262}
- {id: 6, label: LEG_A, length: 0.2352206085246898, volume: 0.21727365803715076, height: 0.2610441767068273}
- {id: 7, label: UNLABELED, length: 0.022581251041510375, volume: 0.0024864706742723413,
  height: 0.882730923694779}
- {id: 8, label: UNLABELED, length: 0.012897907723246227, volume: 0.0010238408658768464,
  height: 0.892904953145917}
- {id: 9, label: UNLABELED, length: 0.015970865961136633, volume: 0.00036565745209887377,
  height: 0.8848728246318607}
- {id: 10, label: UNLABELED, length: 0.020559176698018267, volume: 0.0027789966359514405,
  height: 0.8694779116465864}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 7]
- [0, 10]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 6]
- [3, 4]
- [4, 9]
- [4, 10]
- [5, 8]
- [7, 8]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
