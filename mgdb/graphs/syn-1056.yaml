id: syn-1056
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_crossed+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_crossed
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.3920745236211806, volume: 0.27012138188608775, height: 0.27849588719153934}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.26665511709724765, volume: 0.4789915966386554,
  height: 0.7905405405405405}
- {id: 2, label: LEG_A, length: 0.3412703592815716, volume: 0.25088702147525677, height: 0.4542619542619543}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
