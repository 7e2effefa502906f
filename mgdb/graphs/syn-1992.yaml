id: syn-1992
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.28695211649274627, volume: 0.2918159025787966, height: 0.2672514619883041}
- {id: 1, label: HEAD_UPARM, length: 0.1098614809395157, volume: 0.19000716332378223,
  height: 0.8508771929824562}
- {id: 2, label: BODY_ARM, length: 0.06457958666649571, volume: 0.14541547277936964,
  height: 0.6216374269005848}
- {id: 3, label: ARM_A, length: 0.2520539349054104, volume: 0.10189828080229227, height: 0.8127074442863916}
- {id: 4, label: LEG_A, length: 0.286552880995832, volume: 0.2708631805157593, height: 0.2615889316787905}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
