id: syn-0610
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.28116912635364594, volume: 0.20268982314942285,
  height: 0.7619912790697675}
- {id: 1, label: LOWBODY, length: 0.05933680595179875, volume: 0.04712485438949486,
  height: 0.6448863636363636}
- {id: 2, label: LOWBODY, length: 0.049373692505996866, volume: 0.09986233188605316,
  height: 0.578125}
- {id: 3, label: BODY, length: 0.04195745786246721, volume: 0.04903102827491263, height: 0.697265625}
- {id: 4, label: HEAD, length: 0.07916237517953423, volume: 0.1511172296939532, height: 0.8895833333333334}
- {id: 5, label: LEG_B, length: 0.24350617668157729, volume: 0.23001164884041087,
  height: 0.2574013157894736}
- {id: 6, label: LEG_A, length: 0.24549436546497957, volume: 0.22016308376575242,
  height: 0.2572408536585365}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
