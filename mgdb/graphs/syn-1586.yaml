id: syn-1586
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.22844305812716315, volume: 0.2431968295904888, height: 0.3943376068376068}
- {id: 1, label: ARM_B, length: 0.1669043425138073, volume: 0.09735799207397622, height: 0.6909340659340659}
- {id: 2, label: BODY, length: 0.07406633794568747, volume: 0.1943196829590489, height: 0.6725427350427351}
- {id: 3, label: UNLABELED, length: 0.01365286250585282, volume: 0.00845442536327609,
  height: 0.782051282051282}
- {id: 4, label: HEAD, length: 0.08339146465697557, volume: 0.11281373844121532, height: 0.8974358974358974}
- {id: 5, label: LEG_A, length: 0.2512939559811128, volume: 0.25667107001321005, height: 0.25393162393162394}
- {id: 6, label: ARM_A, length: 0.18224797826940078, volume: 0.08718626155878467,
  height: 0.8084693084693084}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
