id: syn-1003
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17491486953046592, volume: 0.09947688877454765,
  height: 0.8344298245614035}
- {id: 1, label: LEG_B, length: 0.2108253254423957, volume: 0.27201783723522854, height: 0.24561403508771934}
- {id: 2, label: BODY, length: 0.08313006912918038, volume: 0.05745647886116114, height: 0.6583564173591875}
- {id: 3, label: LOWBODY, length: 0.03981329943763271, volume: 0.0863562301689392,
  height: 0.5701754385964912}
- {id: 4, label: UNLABELED, length: 0.014606427123165832, volume: 0.004030529114141155,
  height: 0.672514619883041}
- {id: 5, label: HEAD, length: 0.08828150708688723, volume: 0.126575765371752, height: 0.8586171310629516}
- {id: 6, label: LEG_A, length: 0.21001016246589127, volume: 0.2584683989366264, height: 0.24561403508771934}
- {id: 7, label: ARM_A, length: 0.17841833978438093, volume: 0.09561787153760398,
  height: 0.8344298245614035}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
