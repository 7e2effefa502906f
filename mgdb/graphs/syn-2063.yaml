id: syn-2063
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15773832426591064, volume: 0.10597211755840238,
  height: 0.7512820512820513}
- {id: 1, label: LEG_B, length: 0.25969980935916576, volume: 0.23737754333082137,
  height: 0.2571631205673758}
- {id: 2, label: BODY, length: 0.07618550869842337, volume: 0.16785983421250938, height: 0.6604166666666668}
- {id: 3, label: HEAD, length: 0.08040727686653734, volume: 0.11868877166541068, height: 0.892549019607843}
- {id: 4, label: ARM_A, length: 0.21232406507801263, volume: 0.1655990957045968, height: 0.7183333333333334}
- {id: 5, label: LEG_A, length: 0.2136450157319503, volume: 0.20450263752825917, height: 0.2935042735042735}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
