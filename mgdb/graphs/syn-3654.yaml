id: syn-3654
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l+lunge_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
  left_arm_pose: lunge_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17755018966608246, volume: 0.10234736073947946,
  height: 0.8902235568902236}
- {id: 1, label: LEG_B, length: 0.19876402706613303, volume: 0.24191194356604237,
  height: 0.27858293075684387}
- {id: 2, label: LOWBODY, length: 0.06782567381513012, volume: 0.16601800048649967,
  height: 0.655047204066812}
- {id: 3, label: HEAD, length: 0.08289276431184531, volume: 0.12442228168328877, height: 0.8882391163092918}
- {id: 4, label: BODY, length: 0.06020615164372829, volume: 0.03375091218681586, height: 0.7736625514403291}
- {id: 5, label: LEG_A, length: 0.21413160336415982, volume: 0.24069569447822917,
  height: 0.2505446623093681}
- {id: 6, label: ARM_A, length: 0.1516021218338658, volume: 0.0873874969593773, height: 0.8558384773662551}
- {id: 7, label: UNLABELED, length: 0.018828310164387393, volume: 0.0010338117246412068,
  height: 0.9053497942386831}
- {id: 8, label: UNLABELED, length: 0.02819915813466778, volume: 0.002432498175626369,
  height: 0.9071134626690184}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
