id: syn-2421
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.15433061109625462, volume: 0.08994546432137644,
  height: 0.7409856715477878}
- {id: 1, label: BODY, length: 0.019516455229021113, volume: 0.033412704508794834,
  height: 0.7751141552511417}
- {id: 2, label: LEG_B, length: 0.22391048757586743, volume: 0.22044703894308318,
  height: 0.28767123287671226}
- {id: 3, label: HEAD, length: 0.07467905922940811, volume: 0.12497119594438896, height: 0.9038051750380518}
- {id: 4, label: LOWBODY, length: 0.06447801071440044, volume: 0.16422152239035254,
  height: 0.6582367404285214}
- {id: 5, label: LEG_A, length: 0.23096837437205886, volume: 0.24763806743989555,
  height: 0.2842465753424658}
- {id: 6, label: ARM_A, length: 0.17575583817528762, volume: 0.11790460096781627,
  height: 0.8505880725058806}
- {id: 7, label: UNLABELED, length: 0.018724428056998674, volume: 0.0003840540748137338,
  height: 0.8575342465753425}
- {id: 8, label: UNLABELED, length: 0.017633440567931855, volume: 0.0003840540748137338,
  height: 0.8438356164383561}
- {id: 9, label: UNLABELED, length: 0.020003294982771345, volume: 0.0006912973346647207,
  height: 0.836986301369863}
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
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
- [7, 9]
- [8, 9]
