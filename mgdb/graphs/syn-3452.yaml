id: syn-3452
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.027696930387874723, volume: 0.002551330336532621,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.14954182925318224, volume: 0.09610010934272872,
  height: 0.8564447383891829}
- {id: 2, label: UNLABELED, length: 0.018492977465991853, volume: 0.0010326813266917751,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.19522403452521342, volume: 0.24164743044587536,
  height: 0.27858293075684387}
- {id: 4, label: BODY, length: 0.055973741092759766, volume: 0.03790547928562751,
  height: 0.7632905013857396}
- {id: 5, label: LOWBODY, length: 0.06393752132376228, volume: 0.15830397278580974,
  height: 0.6493606701940037}
- {id: 6, label: HEAD, length: 0.08341445115479236, volume: 0.12537966225246022, height: 0.8879606423466072}
- {id: 7, label: LEG_A, length: 0.2103179138858717, volume: 0.24091847892115179, height: 0.2505446623093681}
- {id: 8, label: ARM_A, length: 0.1492106930566851, volume: 0.09269833556068523, height: 0.8556731334509111}
- {id: 9, label: UNLABELED, length: 0.018492977465991843, volume: 0.0010326813266917751,
  height: 0.9053497942386831}
- {id: 10, label: UNLABELED, length: 0.027696930387874723, volume: 0.002429838415745353,
  height: 0.9071134626690184}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
