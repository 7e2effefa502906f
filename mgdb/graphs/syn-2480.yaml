id: syn-2480
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.19081397304867104, volume: 0.11727795622618957,
  height: 0.6906534325889165}
- {id: 1, label: LEG_B, length: 0.2687943637041849, volume: 0.24508851871218346, height: 0.40364265364265367}
- {id: 2, label: LOWBODY, length: 0.0635921347459866, volume: 0.12362739971614252,
  height: 0.6467236467236466}
- {id: 3, label: BODY, length: 0.024636290521296025, volume: 0.032942406812579365,
  height: 0.7435897435897435}
- {id: 4, label: HEAD_UPARM, length: 0.10210415557237473, volume: 0.17950250242772836,
  height: 0.8846153846153845}
- {id: 5, label: LEG_A, length: 0.2566660272628016, volume: 0.23097034436393515, height: 0.2701400254591743}
- {id: 6, label: LOWARM_A, length: 0.09339305514468522, volume: 0.0705908717412415,
  height: 0.7083333333333333}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
