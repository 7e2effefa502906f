id: syn-2991
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.09315099194690604, volume: 0.08890479599141016,
  height: 0.6796942291128338}
- {id: 1, label: UNLABELED, length: 0.02242801949871754, volume: 0.001503221188260558,
  height: 0.548062015503876}
- {id: 2, label: UNLABELED, length: 0.019147481287546262, volume: 0.0009305654974946313,
  height: 0.5746124031007752}
- {id: 3, label: LEG_B, length: 0.04008590466002381, volume: 0.02906227630637079,
  height: 0.42441860465116277}
- {id: 4, label: LEG_A, length: 0.18379621554938663, volume: 0.11216893342877594,
  height: 0.22785160575858251}
- {id: 5, label: LEG_B, length: 0.03739738299696746, volume: 0.06728704366499642,
  height: 0.5062984496124031}
- {id: 6, label: HEAD_UPARM, length: 0.10151899887377802, volume: 0.17780959198282031,
  height: 0.8945182724252492}
- {id: 7, label: BODY, length: 0.08655837101674413, volume: 0.20150322118826056, height: 0.6626886984904121}
- {id: 8, label: ARM_A, length: 0.1626129094301867, volume: 0.09749463135289906, height: 0.798611111111111}
- {id: 9, label: LEG_A, length: 0.21701806708987795, volume: 0.21989978525411594,
  height: 0.2743055555555556}
- {id: 10, label: UNLABELED, length: 0.015008103705633996, volume: 0.001002147458840372,
  height: 0.7383720930232558}
- {id: 11, label: UNLABELED, length: 0.021277553944231465, volume: 0.0024337866857551895,
  height: 0.7348837209302326}
edges:
- [0, 1]
- [0, 2]
- [0, 6]
- [0, 7]
- [0, 8]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 7]
- [5, 9]
- [6, 7]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 10]
- [8, 11]
- [10, 11]
