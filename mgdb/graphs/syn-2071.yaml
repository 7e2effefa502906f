id: syn-2071
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18375577741652557, volume: 0.10751368699263734,
  height: 0.7984761904761903}
- {id: 1, label: LEG_B, length: 0.2549310385840198, volume: 0.2422125731546158, height: 0.2571631205673758}
- {id: 2, label: BODY, length: 0.07442149879432768, volume: 0.1666981310175571, height: 0.6604166666666668}
- {id: 3, label: HEAD, length: 0.07784229751254323, volume: 0.11884085331319613, height: 0.892549019607843}
- {id: 4, label: ARM_A, length: 0.20315443019498639, volume: 0.16424391164810268,
  height: 0.7228571428571429}
- {id: 5, label: LEG_A, length: 0.20589495749759734, volume: 0.20049084387389088,
  height: 0.2935042735042735}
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
