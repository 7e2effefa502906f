id: syn-1979
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.02632840645812096, volume: 0.0015515903801396431,
  height: 0.5861111111111111}
- {id: 1, label: UNLABELED, length: 0.021532351408104444, volume: 0.00126066718386346,
  height: 0.5972222222222222}
- {id: 2, label: UNLABELED, length: 0.011834348646751737, volume: 0.0010667183863460046,
  height: 0.611111111111111}
- {id: 3, label: ARM_B, length: 0.14286439997686198, volume: 0.08591931730023274,
  height: 0.7644675925925927}
- {id: 4, label: BODY, length: 0.017751522970127616, volume: 0.02754072924747867,
  height: 0.7847222222222222}
- {id: 5, label: HEAD, length: 0.07417493935799281, volume: 0.11889061287820017, height: 0.9027777777777778}
- {id: 6, label: LOWBODY, length: 0.0772378941741554, volume: 0.19036074476338247,
  height: 0.6666666666666666}
- {id: 7, label: LEG_B, length: 0.20989820309048998, volume: 0.22207137315748643,
  height: 0.30555555555555547}
- {id: 8, label: LEG_A, length: 0.26246639832545576, volume: 0.2547517455391777, height: 0.2740162037037037}
- {id: 9, label: ARM_A, length: 0.15591153559193938, volume: 0.09658650116369279,
  height: 0.8499103942652325}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 9]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
