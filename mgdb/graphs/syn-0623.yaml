id: syn-0623
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_crossed+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_crossed
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.3652706286586091, volume: 0.2710772204918913, height: 0.25841631104789003}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2752200178961401, volume: 0.47084094082268285,
  height: 0.736842105263158}
- {id: 2, label: LEG_A, length: 0.3595093534452508, volume: 0.25808183868542584, height: 0.25841631104789003}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
