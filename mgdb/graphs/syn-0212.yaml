id: syn-0212
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1914047682820343, volume: 0.13149223285736703, height: 0.8925189393939396}
- {id: 1, label: LEG_B, length: 0.23678090520055592, volume: 0.23426957476855487,
  height: 0.24481658692185004}
- {id: 2, label: BODY, length: 0.07346440053031048, volume: 0.1914326063078613, height: 0.6070707070707071}
- {id: 3, label: HEAD, length: 0.0741157137875814, volume: 0.08222187352895026, height: 0.8474747474747476}
- {id: 4, label: LEG_A, length: 0.23282944391748356, volume: 0.23866310999529267,
  height: 0.2536075036075036}
- {id: 5, label: ARM_A, length: 0.19140476828203434, volume: 0.12192060254197397,
  height: 0.8925189393939396}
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
