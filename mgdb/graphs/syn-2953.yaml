id: syn-2953
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.028158999276128527, volume: 0.0012705530642750371,
  height: 0.9678217821782178}
- {id: 1, label: UNLABELED, length: 0.01442130307108176, volume: 0.0006726457399103138,
  height: 0.9381188118811881}
- {id: 2, label: UNLABELED, length: 0.01763210054016323, volume: 0.0002989536621823617,
  height: 0.9900990099009901}
- {id: 3, label: UNLABELED, length: 0.01914097477036153, volume: 0.0018684603886397605,
  height: 0.9665841584158416}
- {id: 4, label: ARM_B, length: 0.14575427364638657, volume: 0.07750373692077726,
  height: 0.8019801980198019}
- {id: 5, label: LEG_B, length: 0.21243689846831423, volume: 0.23931240657698052,
  height: 0.21445544554455448}
- {id: 6, label: BODY, length: 0.022895126097333254, volume: 0.03841554559043348,
  height: 0.6330033003300329}
- {id: 7, label: LOWBODY, length: 0.06686645577997373, volume: 0.17399103139013447,
  height: 0.5301155115511551}
- {id: 8, label: LEG_A, length: 0.21568610108476746, volume: 0.2387144992526158, height: 0.21515613099771513}
- {id: 9, label: HEAD, length: 0.09899890501924927, volume: 0.12272047832585947, height: 0.7355021216407356}
- {id: 10, label: ARM_A, length: 0.08069981945562205, volume: 0.08325859491778773,
  height: 0.6730731896719083}
- {id: 11, label: LOWARM_A, length: 0.07730904279061837, volume: 0.021973094170403582,
  height: 0.826182618261826}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 6]
- [4, 9]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 9]
- [6, 10]
- [7, 8]
- [7, 10]
- [9, 10]
- [9, 11]
- [10, 11]
