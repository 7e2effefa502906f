id: syn-0646
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18396519270484105, volume: 0.1005599104143337, height: 0.8968058968058967}
- {id: 1, label: LEG_B, length: 0.25208075105360245, volume: 0.24602463605823063,
  height: 0.2722829212190913}
- {id: 2, label: BODY, length: 0.073642750045656, volume: 0.19148936170212766, height: 0.6697635135135135}
- {id: 3, label: HEAD, length: 0.08359912606659817, volume: 0.12082866741321387, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.2556769613979232, volume: 0.2361702127659574, height: 0.271995399654974}
- {id: 5, label: ARM_A, length: 0.15103521873137918, volume: 0.10492721164613661,
  height: 0.7562162162162162}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
