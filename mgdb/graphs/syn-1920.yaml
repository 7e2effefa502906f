id: syn-1920
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02201935348448827, volume: 0.0013517427826590712,
  height: 0.8087912087912086}
- {id: 1, label: UNLABELED, length: 0.016708704784874254, volume: 0.000772424447233755,
  height: 0.8186813186813187}
- {id: 2, label: ARM_B, length: 0.15583913585358128, volume: 0.08631843197837212,
  height: 0.7560439560439559}
- {id: 3, label: HEAD, length: 0.07799047547920919, volume: 0.11460847735830838, height: 0.7630494505494505}
- {id: 4, label: LEG_B, length: 0.23714752859777985, volume: 0.25393453702809693,
  height: 0.22664835164835162}
- {id: 5, label: BODY, length: 0.07410907926837537, volume: 0.19455440764700202, height: 0.5720749838396898}
- {id: 6, label: ARM_A, length: 0.1794265732769279, volume: 0.10418074732065269, height: 0.8206205559146734}
- {id: 7, label: LEG_A, length: 0.2367591492547638, volume: 0.24427923143767502, height: 0.22664835164835162}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
