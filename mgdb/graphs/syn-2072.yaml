id: syn-2072
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19055458070944542, volume: 0.09942879271952754,
  height: 0.8784271284271284}
- {id: 1, label: LEG_A, length: 0.25221269285518366, volume: 0.26091586794462196,
  height: 0.2643239113827349}
- {id: 2, label: BODY, length: 0.07401139885589768, volume: 0.16710233323651855, height: 0.6818181818181819}
- {id: 3, label: UNLABELED, length: 0.011552141599385932, volume: 0.004163036111917901,
  height: 0.7922077922077921}
- {id: 4, label: HEAD, length: 0.07102148459825554, volume: 0.1157904927872979, height: 0.9025974025974025}
- {id: 5, label: LEG_A, length: 0.018683463517108492, volume: 0.017523477587375352,
  height: 0.5757575757575757}
- {id: 6, label: ARM_A, length: 0.18488960838432938, volume: 0.14619033788362862,
  height: 0.7407844680571954}
- {id: 7, label: LEG_B, length: 0.19707462948039384, volume: 0.1888856617291122, height: 0.441017316017316}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
