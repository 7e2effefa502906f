id: syn-2306
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_crossed+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_crossed
  leg_pose: squat
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2711900154700817, volume: 0.44721932309527357,
  height: 0.7459016393442622}
- {id: 1, label: LEG_B, length: 0.3751759891540816, volume: 0.28410615774563885, height: 0.28247162673392184}
- {id: 2, label: LEG_A, length: 0.35363399537583673, volume: 0.2686745191590875, height: 0.26821493624772313}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
