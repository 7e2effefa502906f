id: syn-2277
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.10785528579583907, volume: 0.10094232943837164,
  height: 0.7099358974358974}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.14657843281489763, volume: 0.2676215604975499,
  height: 0.8520299145299145}
- {id: 2, label: BODY, length: 0.03525564691480159, volume: 0.02849604221635884, height: 0.6481481481481481}
- {id: 3, label: BODY_LEGS, length: 0.29991946097479666, volume: 0.313230305314738,
  height: 0.28931623931623934}
- {id: 4, label: LEG_A, length: 0.060209878135612536, volume: 0.09182058047493402,
  height: 0.5886752136752136}
- {id: 5, label: ARM_A, length: 0.17274065148916273, volume: 0.10297776102525442,
  height: 0.676923076923077}
- {id: 6, label: LEG_B, length: 0.17744064387488984, volume: 0.09491142103279306,
  height: 0.43236074270557034}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
