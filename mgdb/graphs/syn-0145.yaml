id: syn-0145
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11326984403634133, volume: 0.1054559043348281, height: 0.7234530175706646}
- {id: 1, label: LEG_B, length: 0.2879054418401314, volume: 0.24245142002989536, height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.08208457586277318, volume: 0.12122571001494768, height: 0.6632034632034631}
- {id: 3, label: HEAD_UPARM, length: 0.11556485238428138, volume: 0.19245142002989538,
  height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.2879054418401314, volume: 0.2329596412556054, height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.11326984403634133, volume: 0.1054559043348281, height: 0.7234530175706646}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
