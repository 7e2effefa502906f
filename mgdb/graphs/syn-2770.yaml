id: syn-2770
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17292525982956905, volume: 0.09815884083233466,
  height: 0.8823731138545952}
- {id: 1, label: LEG_B, length: 0.24862265085687868, volume: 0.26353633293387074,
  height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.0691326994442765, volume: 0.17452881577513887, height: 0.6916323731138547}
- {id: 3, label: HEAD, length: 0.07853599370617777, volume: 0.12114609434578928, height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.24228133182231615, volume: 0.25329556596579145,
  height: 0.29638028050726467}
- {id: 5, label: ARM_A, length: 0.15347226431312683, volume: 0.08682863056977884,
  height: 0.7672610882487427}
- {id: 6, label: UNLABELED, length: 0.03502980002765498, volume: 0.0025057195772960014,
  height: 0.6472663139329807}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
