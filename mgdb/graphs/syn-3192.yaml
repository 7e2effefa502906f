id: syn-3192
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10093673415675618, volume: 0.08471351046585383,
  height: 0.6249084249084248}
- {id: 1, label: LEG_B, length: 0.23001814482360142, volume: 0.25942631616040596,
  height: 0.2451770451770452}
- {id: 2, label: HEAD_UPARM, length: 0.09302236243285066, volume: 0.16357741912749316,
  height: 0.8612685560053981}
- {id: 3, label: LOWBODY, length: 0.0545311027145295, volume: 0.11318627105504264,
  height: 0.576068376068376}
- {id: 4, label: BODY, length: 0.019892697013390092, volume: 0.020085982098808935,
  height: 0.6871794871794871}
- {id: 5, label: LEG_A, length: 0.24199089413849098, volume: 0.26598068926633306,
  height: 0.2441724941724941}
- {id: 6, label: ARM_A, length: 0.16509235115444099, volume: 0.08950595531749948,
  height: 0.6967521367521368}
- {id: 7, label: UNLABELED, length: 0.019872668324495264, volume: 0.0011276340827401509,
  height: 0.5153846153846153}
- {id: 8, label: UNLABELED, length: 0.01865764144095593, volume: 0.0009866798223976318,
  height: 0.5179487179487179}
- {id: 9, label: UNLABELED, length: 0.0315065518527705, volume: 0.0010571569525688915,
  height: 0.48307692307692307}
- {id: 10, label: UNLABELED, length: 0.024478851947718348, volume: 0.00035238565085629717,
  height: 0.4807692307692307}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
