id: syn-4657
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 825
nodes:
- {id: 0, label: ARM_A, length: 0.1446856136545596, volume: 0.0975467289719626, height: 0.5765283355644801}
- {id: 1, label: BODY, length: 0.030467776787764758, volume: 0.025481892523364486,
  height: 0.680722891566265}
- {id: 2, label: LOWBODY, length: 0.04473216989947401, volume: 0.060820677570093455,
  height: 0.6024096385542168}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.13073538755245734, volume: 0.2665741822429906,
  height: 0.8554216867469879}
- {id: 4, label: LEG_A, length: 0.2554423283753897, volume: 0.24058119158878502, height: 0.28263052208835343}
- {id: 5, label: LEG_B, length: 0.24088101792458652, volume: 0.22692757009345793,
  height: 0.2809536016406049}
- {id: 6, label: ARM_B, length: 0.0947759646615289, volume: 0.07885514018691589, height: 0.6144578313253013}
- {id: 7, label: UNLABELED, length: 0.027811964356474362, volume: 0.0018983644859813084,
  height: 0.48795180722891573}
- {id: 8, label: UNLABELED, length: 0.030467776787764717, volume: 0.001314252336448598,
  height: 0.48795180722891573}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
