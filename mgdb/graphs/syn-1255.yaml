id: syn-1255
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.14398254586132697, volume: 0.10892547660311959,
  height: 0.6695652173913044}
- {id: 1, label: LEG_B, length: 0.20320191307920135, volume: 0.2119584055459272, height: 0.4038095238095239}
- {id: 2, label: BODY, length: 0.06257195134544083, volume: 0.13994800693240902, height: 0.6477777777777779}
- {id: 3, label: HEAD, length: 0.0941840330101052, volume: 0.11507798960138649, height: 0.8592592592592592}
- {id: 4, label: LEG_A, length: 0.2319470241004835, volume: 0.2654246100519931, height: 0.27478260869565213}
- {id: 5, label: HEAD, length: 0.08299581244448302, volume: 0.019670710571923745,
  height: 0.9377777777777778}
- {id: 6, label: ARM_A, length: 0.09792440443069207, volume: 0.09618717504332755,
  height: 0.8333333333333334}
- {id: 7, label: LOWARM_A, length: 0.083192315728267, volume: 0.04280762564991335,
  height: 0.9766666666666666}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 7]
- [6, 7]
