id: syn-2797
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: LEG_B, length: 0.26000531727334447, volume: 0.25743633640059915,
  height: 0.2311975890985325}
- {id: 1, label: BODY, length: 0.07723767019107364, volume: 0.18831585705114484, height: 0.5936478758169935}
- {id: 2, label: ARM_B, length: 0.17231535461816475, volume: 0.1072116413438904, height: 0.8298100490196079}
- {id: 3, label: HEAD, length: 0.08090571461993579, volume: 0.11395249304515298, height: 0.7705269607843137}
- {id: 4, label: LEG_A, length: 0.22632654883703884, volume: 0.24352664241386682,
  height: 0.3916962174940898}
- {id: 5, label: ARM_A, length: 0.18320939446044254, volume: 0.08955702974534559,
  height: 0.590133101851852}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
