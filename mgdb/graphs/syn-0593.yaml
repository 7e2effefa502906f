id: syn-0593
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.21137677102583968, volume: 0.07834669956816781,
  height: 0.650877192982456}
- {id: 1, label: BODY, length: 0.02814849881497558, volume: 0.04750154225786552, height: 0.7251461988304093}
- {id: 2, label: LEG_B, length: 0.2563118715578012, volume: 0.27205428747686616, height: 0.2595226805753122}
- {id: 3, label: HEAD_UPARM, length: 0.0887329536765908, volume: 0.13458770306395232,
  height: 0.8771929824561404}
- {id: 4, label: LOWBODY, length: 0.07162973486933939, volume: 0.11957639317293853,
  height: 0.587719298245614}
- {id: 5, label: LEG_A, length: 0.24113336213424952, volume: 0.2543697306189595, height: 0.2535737491877843}
- {id: 6, label: ARM_A, length: 0.1026668079212038, volume: 0.09356364384125027, height: 0.6443713450292399}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
