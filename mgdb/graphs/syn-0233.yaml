id: syn-0233
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16153559278557547, volume: 0.09493073047858942,
  height: 0.8827220077220079}
- {id: 1, label: LEG_B, length: 0.24877271019539846, volume: 0.2512594458438287, height: 0.2596319723979298}
- {id: 2, label: HEAD, length: 0.07921827975650561, volume: 0.10925692695214105, height: 0.897804054054054}
- {id: 3, label: BODY, length: 0.0770918374478495, volume: 0.20796599496221663, height: 0.6697635135135135}
- {id: 4, label: LEG_A, length: 0.24919483223287744, volume: 0.23913727959697734,
  height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.18418674758179357, volume: 0.09744962216624685,
  height: 0.8342607313195549}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
