id: syn-0659
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.23655375109237173, volume: 0.2322201607915894, height: 0.2476190476190477}
- {id: 1, label: ARM_B, length: 0.10629807603201909, volume: 0.08688930117501546,
  height: 0.643640350877193}
- {id: 2, label: BODY, length: 0.0878633657181344, volume: 0.13224077509791798, height: 0.5802968960863697}
- {id: 3, label: HEAD_UPARM, length: 0.10921461749407546, volume: 0.15697794269222842,
  height: 0.8586171310629516}
- {id: 4, label: LEG_A, length: 0.26251330552594687, volume: 0.2899402185116471, height: 0.2690058479532164}
- {id: 5, label: ARM_A, length: 0.19755688413745248, volume: 0.10173160173160176,
  height: 0.699055330634278}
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
