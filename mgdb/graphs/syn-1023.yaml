id: syn-1023
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_on_body+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.37206193074373045, volume: 0.28920319775103226,
  height: 0.24608819345661456}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.25732678137207726, volume: 0.43652815602213835,
  height: 0.7456140350877194}
- {id: 2, label: LEG_A, length: 0.3706112878841924, volume: 0.2742686462268295, height: 0.24608819345661456}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
