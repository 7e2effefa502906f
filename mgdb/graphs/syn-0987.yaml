id: syn-0987
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17744846902046787, volume: 0.10505014956888968,
  height: 0.8210227272727272}
- {id: 1, label: BODY, length: 0.07059030149593598, volume: 0.17393982051733242, height: 0.6525252525252525}
- {id: 2, label: HEAD, length: 0.1222291208796966, volume: 0.14112264648953018, height: 0.921911421911422}
- {id: 3, label: LEG_B, length: 0.23717184431605456, volume: 0.2537392222417737, height: 0.2712490761271249}
- {id: 4, label: ARM_A, length: 0.17137408578492078, volume: 0.10469822276966392,
  height: 0.8200757575757576}
- {id: 5, label: LEG_A, length: 0.2211861785029242, volume: 0.22144993841281016, height: 0.2856614929785661}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
