id: syn-3486
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.19138329345296806, volume: 0.11663691758478488,
  height: 0.7236781609195404}
- {id: 1, label: LEG_B, length: 0.3093396259548419, volume: 0.2572167169323567, height: 0.2566913580246914}
- {id: 2, label: LOWARM_A, length: 0.0927384054995804, volume: 0.1951744937526928,
  height: 0.6394771241830065}
- {id: 3, label: HEAD_UPARM, length: 0.11572288979051822, volume: 0.19092755585646579,
  height: 0.8733333333333332}
- {id: 4, label: LEG_A, length: 0.2908157853020914, volume: 0.24004431587369973, height: 0.2715839243498819}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
