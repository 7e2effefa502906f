id: syn-0318
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1769242428731448, volume: 0.13223270440251575, height: 0.6953725038402458}
- {id: 1, label: BODY, length: 0.01771047568507924, volume: 0.026729559748427677,
  height: 0.7598566308243726}
- {id: 2, label: HEAD, length: 0.07534873759666019, volume: 0.1117924528301887, height: 0.8947772657450076}
- {id: 3, label: LEG_B, length: 0.23050149084321908, volume: 0.219811320754717, height: 0.26082342954159593}
- {id: 4, label: LOWBODY, length: 0.06678936119132976, volume: 0.15471698113207547,
  height: 0.6373207885304658}
- {id: 5, label: LEG_A, length: 0.23143390362453672, volume: 0.2509433962264151, height: 0.2762565641410351}
- {id: 6, label: ARM_A, length: 0.20129178818603014, volume: 0.1037735849056604, height: 0.8215352449223416}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
