id: syn-3586
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.20744097823166058, volume: 0.11064705526299859,
  height: 0.8273273273273273}
- {id: 1, label: BODY, length: 0.07371921413834014, volume: 0.13818776103141456, height: 0.5666666666666667}
- {id: 2, label: LEG_A, length: 0.2552971718663328, volume: 0.27328854185581986, height: 0.2334667429007051}
- {id: 3, label: LEG_A, length: 0.07248643246395384, volume: 0.12856364626838568,
  height: 0.47272727272727283}
- {id: 4, label: HEAD_UPARM, length: 0.08946050149121136, volume: 0.14545124387143632,
  height: 0.7516835016835016}
- {id: 5, label: ARM_A, length: 0.16334642295749413, volume: 0.11827371224502148,
  height: 0.5638047138047138}
- {id: 6, label: LEG_B, length: 0.13824927885100724, volume: 0.08558803946492342,
  height: 0.3394660894660894}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
