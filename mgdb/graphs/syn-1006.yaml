id: syn-1006
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15079874435080523, volume: 0.09719394529521112,
  height: 0.6163855421686747}
- {id: 1, label: HEAD, length: 0.08631188705334548, volume: 0.1159599893777109, height: 0.7582329317269078}
- {id: 2, label: BODY, length: 0.08766276999860413, volume: 0.205010179693724, height: 0.5609939759036144}
- {id: 3, label: ARM_A, length: 0.20596234278157666, volume: 0.12233336283969196,
  height: 0.8415480102227091}
- {id: 4, label: LEG_B, length: 0.23241736537019175, volume: 0.22386474285208463,
  height: 0.23493975903614459}
- {id: 5, label: LEG_A, length: 0.23684689044547672, volume: 0.23563777994157742,
  height: 0.22403901319563968}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
