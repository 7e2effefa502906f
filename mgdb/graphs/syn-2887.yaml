id: syn-2887
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.2619567420197363, volume: 0.2545937334041423, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.19907987050637277, volume: 0.10260223048327138,
  height: 0.8182441700960219}
- {id: 2, label: BODY, length: 0.07712931509107403, volume: 0.15241635687732344, height: 0.6916323731138547}
- {id: 3, label: HEAD_UPARM, length: 0.08570689648107487, volume: 0.14986723313860859,
  height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.2681091404772235, volume: 0.25342538502389805, height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.10801803542451864, volume: 0.08709506107275623,
  height: 0.7336860670194002}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
