id: syn-0384
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17026100958774126, volume: 0.08882928368570527,
  height: 0.8783524904214559}
- {id: 1, label: LEG_B, length: 0.22980880869075676, volume: 0.21899652887346163,
  height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.08656669668082106, volume: 0.2166298516882297, height: 0.6535947712418301}
- {id: 3, label: HEAD, length: 0.07848496600141451, volume: 0.11154938466393184, height: 0.8949652777777777}
- {id: 4, label: LOWBODY, length: 0.014894976279426606, volume: 0.02272010097822657,
  height: 0.5381944444444444}
- {id: 5, label: ARM_A, length: 0.19409890445254982, volume: 0.14484064373619437,
  height: 0.7125420875420875}
- {id: 6, label: LEG_A, length: 0.22588463830729008, volume: 0.19643420637425055,
  height: 0.2399870801033591}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
