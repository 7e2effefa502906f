id: syn-1415
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.035914196821850854, volume: 0.001532567049808429,
  height: 0.4966292134831459}
- {id: 1, label: ARM_B, length: 0.22659591343940302, volume: 0.08939974457215835,
  height: 0.6408368849283224}
- {id: 2, label: BODY_LEGS, length: 0.42004171400420975, volume: 0.7186462324393358,
  height: 0.32209737827715346}
- {id: 3, label: HEAD, length: 0.08834371879872746, volume: 0.1003831417624521, height: 0.7800963081861958}
- {id: 4, label: ARM_A, length: 0.22910445693580903, volume: 0.09003831417624521,
  height: 0.8336353751359188}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
