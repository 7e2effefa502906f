id: syn-3168
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23945743794308208, volume: 0.10818039973252098,
  height: 0.8210283454185894}
- {id: 1, label: BODY_LEGS, length: 0.3932527099396124, volume: 0.6737499071253437,
  height: 0.37250554323725055}
- {id: 2, label: BODY, length: 0.0224054860075376, volume: 0.010476261237833418, height: 0.7865853658536586}
- {id: 3, label: HEAD, length: 0.10608448575210537, volume: 0.11865666097035442, height: 0.9024390243902439}
- {id: 4, label: ARM_A, length: 0.2387998803576625, volume: 0.08893677093394754, height: 0.675261324041812}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
