id: syn-4496
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1995
nodes:
- {id: 0, label: LEG_B, length: 0.0330983451804882, volume: 0.014275766016713093,
  height: 0.037535014005602246}
- {id: 1, label: LEG_A, length: 0.13561661300976344, volume: 0.10306406685236769,
  height: 0.17058823529411768}
- {id: 2, label: LEG_B, length: 0.05673593926948558, volume: 0.023589832869080778,
  height: 0.01742919389978214}
- {id: 3, label: LEG_A, length: 0.12561857874117363, volume: 0.09932103064066852,
  height: 0.17612958226768968}
- {id: 4, label: ARM_B, length: 0.14470020185234744, volume: 0.08408774373259054,
  height: 0.8108597285067874}
- {id: 5, label: BODY, length: 0.019493579809243634, volume: 0.023241643454038997,
  height: 0.676470588235294}
- {id: 6, label: HEAD, length: 0.11279519919725732, volume: 0.12177924791086352, height: 0.8058823529411766}
- {id: 7, label: BODY_LEGS, length: 0.15845567498217109, volume: 0.4104282729805014,
  height: 0.4823529411764706}
- {id: 8, label: ARM_A, length: 0.1587594514904733, volume: 0.11472841225626741, height: 0.7793103448275863}
- {id: 9, label: UNLABELED, length: 0.01772304056839434, volume: 0.0008704735376044569,
  height: 0.9705882352941176}
- {id: 10, label: UNLABELED, length: 0.016364458025614877, volume: 0.0033948467966573815,
  height: 0.9352941176470589}
- {id: 11, label: UNLABELED, length: 0.020638917873587032, volume: 0.0012186629526462396,
  height: 0.9764705882352941}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 7]
- [2, 3]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [6, 10]
- [7, 8]
- [8, 10]
- [9, 10]
- [9, 11]
- [10, 11]
