id: syn-3378
topology: ARM+BODY+HEAD+HEAD_UPARM+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.05205646973876735, volume: 0.006930407161420733,
  height: 0.9058823529411765}
- {id: 1, label: ARM_A, length: 0.08560713612698549, volume: 0.07525267109442679,
  height: 0.8320261437908497}
- {id: 2, label: LOWARM_A, length: 0.0475387184715366, volume: 0.01241697949754548,
  height: 0.9270588235294117}
- {id: 3, label: HEAD, length: 0.02913909692926699, volume: 0.020040427375108284,
  height: 0.9210084033613448}
- {id: 4, label: HEAD, length: 0.052228413360248825, volume: 0.052035807103667335,
  height: 0.8647058823529412}
- {id: 5, label: BODY, length: 0.02209826728983332, volume: 0.016979497545480796,
  height: 0.7764705882352941}
- {id: 6, label: HEAD_UPARM, length: 0.19718312891284936, volume: 0.16390412936760035,
  height: 0.9073170731707318}
- {id: 7, label: LOWBODY, length: 0.09281990938790062, volume: 0.26041004909038407,
  height: 0.6352941176470589}
- {id: 8, label: LEG_B, length: 0.21702386864751005, volume: 0.2084897487727404, height: 0.24956195244055082}
- {id: 9, label: LEG_A, length: 0.20430499113510117, volume: 0.18354028299162575,
  height: 0.24806007509386732}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
