id: syn-3095
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1093646454970064, volume: 0.08891053290663699, height: 0.6256410256410255}
- {id: 1, label: LOWBODY, length: 0.05423061820556818, volume: 0.025740921107555305,
  height: 0.5006993006993006}
- {id: 2, label: LEG_B, length: 0.2408654008760784, volume: 0.2539307082231807, height: 0.25026833631484785}
- {id: 3, label: LOWBODY, length: 0.023463601523461646, volume: 0.01753165437595659,
  height: 0.4910256410256409}
- {id: 4, label: BODY, length: 0.052892220962006194, volume: 0.048072909419785724,
  height: 0.5775641025641025}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.10569976302043611, volume: 0.21817169890079308,
  height: 0.8454212454212454}
- {id: 6, label: LOWBODY, length: 0.05423061820556818, volume: 0.02212327814108807,
  height: 0.5006993006993006}
- {id: 7, label: LEG_A, length: 0.24988848621286835, volume: 0.24307777932377903,
  height: 0.24458041958041943}
- {id: 8, label: ARM_A, length: 0.10936464549700643, volume: 0.08244051760122444,
  height: 0.6256410256410255}
edges:
- [0, 4]
- [0, 5]
- [0, 8]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 8]
