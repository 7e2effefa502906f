id: syn-0713
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23472963538054842, volume: 0.2298964529632077, height: 0.3996702181633689}
- {id: 1, label: ARM_B, length: 0.14502627553947428, volume: 0.10541969596827494,
  height: 0.7191780821917809}
- {id: 2, label: BODY, length: 0.08095900414113075, volume: 0.17118307997356244, height: 0.6784083496412262}
- {id: 3, label: HEAD, length: 0.09078183356379108, volume: 0.12756113681427625, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.27216590737686436, volume: 0.2622824410663141, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.17633734399819107, volume: 0.10365719321436438,
  height: 0.7718651211801897}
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
