id: syn-0312
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.14812443744329798, volume: 0.08118619348565871,
  height: 0.7882107459572248}
- {id: 1, label: HEAD, length: 0.07704300493562147, volume: 0.12429103872954139, height: 0.9014084507042256}
- {id: 2, label: BODY, length: 0.013747952953144483, volume: 0.012963863231242911,
  height: 0.7887323943661971}
- {id: 3, label: LEG_B, length: 0.24957515899817587, volume: 0.25895316804407714,
  height: 0.2706023374288282}
- {id: 4, label: LOWBODY, length: 0.06585471113319019, volume: 0.17987360233349536,
  height: 0.6830985915492958}
- {id: 5, label: ARM_A, length: 0.19565844847513486, volume: 0.0975530708151029, height: 0.8470266040688578}
- {id: 6, label: LEG_A, length: 0.24999628606143515, volume: 0.24517906336088155,
  height: 0.2706023374288282}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
