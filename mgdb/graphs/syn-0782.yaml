id: syn-0782
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat+upper_arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.20395664008932846, volume: 0.11597418313836225,
  height: 0.5818713450292398}
- {id: 1, label: LEG_B, length: 0.15434899891223106, volume: 0.077349737797499, height: 0.17032163742690062}
- {id: 2, label: LEG_A, length: 0.10405875869065526, volume: 0.18576038725292457,
  height: 0.4198830409356725}
- {id: 3, label: HEAD_UPARM, length: 0.09174751778263704, volume: 0.14481645824929407,
  height: 0.8764132553606239}
- {id: 4, label: LOWBODY, length: 0.07720276339509222, volume: 0.12303348124243647,
  height: 0.5798470535312641}
- {id: 5, label: BODY, length: 0.020417024430010203, volume: 0.019766034691407825,
  height: 0.7192982456140351}
- {id: 6, label: LEG_A, length: 0.243616759208195, volume: 0.24112545381202097, height: 0.2534113060428851}
- {id: 7, label: ARM_A, length: 0.10465153749185079, volume: 0.09217426381605485,
  height: 0.6443713450292399}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
