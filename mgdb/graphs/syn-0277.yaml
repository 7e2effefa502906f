id: syn-0277
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18576114042398406, volume: 0.10253983278119577,
  height: 0.771404109589041}
- {id: 1, label: LEG_B, length: 0.25348340953532633, volume: 0.26329073986433194,
  height: 0.26900933095096274}
- {id: 2, label: BODY, length: 0.07287220517099675, volume: 0.19088184256191829, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.0789909565558528, volume: 0.11042751222590313, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2296895830871316, volume: 0.23757690487458588, height: 0.44661883018047405}
- {id: 5, label: ARM_A, length: 0.1792027052267086, volume: 0.095283167692065, height: 0.6815068493150684}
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
