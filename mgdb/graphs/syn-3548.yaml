id: syn-3548
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10307519912267973, volume: 0.10978630263233685,
  height: 0.5088235294117648}
- {id: 1, label: LOWBODY, length: 0.06340984121893273, volume: 0.09734462300558724,
  height: 0.4625}
- {id: 2, label: LEG_B, length: 0.2370246849010897, volume: 0.26415529059385984, height: 0.19786585365853657}
- {id: 3, label: BODY, length: 0.0323076167001357, volume: 0.040550659524220954, height: 0.5687500000000001}
- {id: 4, label: LEG_A, length: 0.2501756694442108, volume: 0.2628880824837279, height: 0.19910714285714284}
- {id: 5, label: HEAD_UPARM, length: 0.09158881308599072, volume: 0.1423881112839122,
  height: 0.7}
- {id: 6, label: ARM_A, length: 0.22241817552696064, volume: 0.08288693047635505,
  height: 0.7992857142857143}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
