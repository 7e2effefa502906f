id: syn-3196
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.21688216179773592, volume: 0.22831153210043603,
  height: 0.4044897538873442}
- {id: 1, label: ARM_B, length: 0.16659755310403976, volume: 0.10457074124191851,
  height: 0.7034589972794404}
- {id: 2, label: BODY, length: 0.07590790118037855, volume: 0.17448503984363253, height: 0.6862745098039216}
- {id: 3, label: UNLABELED, length: 0.01714562993578716, volume: 0.007216959855660803,
  height: 0.7951807228915664}
- {id: 4, label: LEG_A, length: 0.26731379017460727, volume: 0.2703352879266276, height: 0.27338985571917296}
- {id: 5, label: HEAD, length: 0.0794675005122683, volume: 0.12516914749661703, height: 0.9036144578313253}
- {id: 6, label: ARM_A, length: 0.1766854632951831, volume: 0.0899112915351075, height: 0.8282271944922547}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
