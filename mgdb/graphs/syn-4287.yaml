id: syn-4287
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.18332515247643832, volume: 0.10075000000000002,
  height: 0.795376712328767}
- {id: 1, label: HEAD_UPARM, length: 0.09468842125523454, volume: 0.146375, height: 0.9041095890410958}
- {id: 2, label: BODY, length: 0.011529228903426099, volume: 0.011125000000000001,
  height: 0.7990867579908675}
- {id: 3, label: LEG_B, length: 0.14709875162483468, volume: 0.07400000000000001,
  height: 0.15810502283105024}
- {id: 4, label: ARM_A, length: 0.12927610796551284, volume: 0.07812500000000001,
  height: 0.7292889758643184}
- {id: 5, label: BODY_LEGS, length: 0.21930982860617684, volume: 0.49062500000000003,
  height: 0.5547945205479451}
- {id: 6, label: LEG_A, length: 0.13988483452488432, volume: 0.0795, height: 0.1643835616438356}
- {id: 7, label: LEG_A, length: 0.02503656075927232, volume: 0.017750000000000005,
  height: 0.002739726027397258}
- {id: 8, label: UNLABELED, length: 0.04985111388422017, volume: 0.0017500000000000003,
  height: 0.5821917808219177}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [6, 7]
