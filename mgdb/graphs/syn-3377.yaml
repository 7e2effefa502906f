id: syn-3377
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10525211540732524, volume: 0.07855614045236306,
  height: 0.8406626506024096}
- {id: 1, label: LOWBODY, length: 0.03163869179400363, volume: 0.03412969283276451,
  height: 0.7906626506024097}
- {id: 2, label: HEAD_UPARM, length: 0.06232902659326627, volume: 0.13137039393764102,
  height: 0.9206110154905335}
- {id: 3, label: LOWBODY, length: 0.06810640235990122, volume: 0.16711980100653673,
  height: 0.6626506024096385}
- {id: 4, label: BODY, length: 0.04227467296772341, volume: 0.024353560478972643,
  height: 0.8779403327596098}
- {id: 5, label: LEG_B, length: 0.25562344714655094, volume: 0.22774339098744723,
  height: 0.2619366354306113}
- {id: 6, label: ARM_A, length: 0.10647078895325246, volume: 0.09677792560883902,
  height: 0.8507530120481926}
- {id: 7, label: LEG_A, length: 0.22673317695087974, volume: 0.22409903395615205,
  height: 0.33017785427423985}
- {id: 8, label: UNLABELED, length: 0.01570338793831356, volume: 0.0008098571180655985,
  height: 0.931726907630522}
- {id: 9, label: UNLABELED, length: 0.0319890779070983, volume: 0.005668999826459189,
  height: 0.9173360107095049}
- {id: 10, label: UNLABELED, length: 0.053879211981685396, volume: 0.00937120379475907,
  height: 0.91241890639481}
edges:
- [0, 1]
- [0, 3]
- [0, 6]
- [0, 9]
- [0, 10]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [4, 9]
- [5, 7]
- [6, 9]
- [6, 10]
- [8, 9]
- [9, 10]
