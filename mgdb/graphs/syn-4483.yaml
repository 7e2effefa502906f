id: syn-4483
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2535
nodes:
- {id: 0, label: LEG_B, length: 0.17257843524790498, volume: 0.08859750155045629,
  height: 0.17157894736842108}
- {id: 1, label: ARM_A, length: 0.11884050686095092, volume: 0.10259590679542836,
  height: 0.65625}
- {id: 2, label: BODY_LEGS, length: 0.18044678759218255, volume: 0.33303800832816516,
  height: 0.49999999999999994}
- {id: 3, label: LEG_A, length: 0.203803344315349, volume: 0.10277310179852929, height: 0.14298245614035085}
- {id: 4, label: BODY, length: 0.047824758454586926, volume: 0.04429875077522814,
  height: 0.7105263157894736}
- {id: 5, label: HEAD_UPARM, length: 0.13768745761291998, volume: 0.25480641445911223,
  height: 0.8749999999999999}
- {id: 6, label: LOWARM_A, length: 0.1388187099161056, volume: 0.07389031629308053,
  height: 0.6644736842105264}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
