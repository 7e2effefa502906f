id: syn-3459
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.2001037535127264, volume: 0.11156878898434743, height: 0.5094619666048238}
- {id: 1, label: BODY, length: 0.05707169450714672, volume: 0.11986583500058844, height: 0.4805194805194805}
- {id: 2, label: UNLABELED, length: 0.011551105000106775, volume: 0.002765682005413676,
  height: 0.5714285714285714}
- {id: 3, label: HEAD, length: 0.09621642070927325, volume: 0.12604448628927856, height: 0.6948051948051949}
- {id: 4, label: LEG_B, length: 0.21056354915552647, volume: 0.25773802518535954,
  height: 0.2030408615774469}
- {id: 5, label: ARM_A, length: 0.1967931253859007, volume: 0.10427209603389433, height: 0.8095238095238093}
- {id: 6, label: LEG_A, length: 0.22770035172931957, volume: 0.27774508650111807,
  height: 0.2111144669284203}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
