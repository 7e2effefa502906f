id: syn-0702
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.24185439677307732, volume: 0.2309446254071661, height: 0.3996702181633689}
- {id: 1, label: ARM_B, length: 0.1487912790306775, volume: 0.10825190010857763, height: 0.7191780821917809}
- {id: 2, label: BODY, length: 0.08128136339686101, volume: 0.17209554831704665, height: 0.6784083496412262}
- {id: 3, label: HEAD, length: 0.09363757681453648, volume: 0.13311617806731812, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.28564410495417025, volume: 0.2553745928338762, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.1487912790306775, volume: 0.10021715526601518, height: 0.7204234122042342}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
