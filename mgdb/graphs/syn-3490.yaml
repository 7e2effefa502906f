id: syn-3490
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1371962104682863, volume: 0.09709359892830101, height: 0.7891566265060241}
- {id: 1, label: LEG_B, length: 0.23353702603166995, volume: 0.22907565961908088,
  height: 0.3978705519753432}
- {id: 2, label: BODY, length: 0.07807084475195374, volume: 0.03325761546974198, height: 0.831797779352705}
- {id: 3, label: LOWBODY, length: 0.0862904992618487, volume: 0.18824625779020326,
  height: 0.6693440428380188}
- {id: 4, label: UNLABELED, length: 0.015115160842835167, volume: 0.0029122255227444814,
  height: 0.8058902275769746}
- {id: 5, label: HEAD, length: 0.06589263811883908, volume: 0.12761372240666316, height: 0.9153949129852743}
- {id: 6, label: LEG_A, length: 0.2467014100562807, volume: 0.2301823053177238, height: 0.2664776754075124}
- {id: 7, label: ARM_A, length: 0.13719621046828634, volume: 0.09161861494554137,
  height: 0.7891566265060241}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
