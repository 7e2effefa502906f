id: syn-2552
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10437102742732356, volume: 0.08839091192032368,
  height: 0.7158730158730159}
- {id: 1, label: LEG_B, length: 0.26592668996151664, volume: 0.24961095549330845,
  height: 0.27050264550264547}
- {id: 2, label: LOWBODY, length: 0.04801744165073765, volume: 0.04056437389770723,
  height: 0.6202380952380953}
- {id: 3, label: BODY, length: 0.036280669259671154, volume: 0.021579001971158834,
  height: 0.771825396825397}
- {id: 4, label: LOWBODY, length: 0.05040811419022064, volume: 0.052391326901130825,
  height: 0.6984126984126983}
- {id: 5, label: LOWBODY, length: 0.025279057461659555, volume: 0.03018985371926548,
  height: 0.6130952380952381}
- {id: 6, label: HEAD_UPARM, length: 0.09762275536020874, volume: 0.18539267558875402,
  height: 0.8920217209690894}
- {id: 7, label: LEG_A, length: 0.26592668996151664, volume: 0.23892519970951343,
  height: 0.27050264550264547}
- {id: 8, label: ARM_A, length: 0.10616755472714533, volume: 0.09295570079883805,
  height: 0.7164682539682539}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [0, 8]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 8]
