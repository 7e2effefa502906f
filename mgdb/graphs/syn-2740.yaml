id: syn-2740
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.1747291333811204, volume: 0.10919480519480518, height: 0.815686274509804}
- {id: 1, label: BODY, length: 0.0841076325895541, volume: 0.19750649350649352, height: 0.7067129629629629}
- {id: 2, label: LEG_B, length: 0.23900637511639003, volume: 0.2452987012987013, height: 0.42277777777777775}
- {id: 3, label: HEAD_UPARM, length: 0.24441971836642104, volume: 0.20820779220779217,
  height: 0.9586879432624115}
- {id: 4, label: LEG_A, length: 0.2577371405465145, volume: 0.2397922077922078, height: 0.2773584905660377}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
