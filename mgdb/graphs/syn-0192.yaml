id: syn-0192
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.207481665338579, volume: 0.10539787698562071, height: 0.7445264930690504}
- {id: 1, label: LEG_B, length: 0.2956913860466146, volume: 0.24843785289467737, height: 0.2673334848829279}
- {id: 2, label: BODY_ARM, length: 0.08979047678361676, volume: 0.21425882707219754,
  height: 0.6691209281570728}
- {id: 3, label: HEAD_UPARM, length: 0.11134508578457508, volume: 0.19039373635473913,
  height: 0.8967871485943775}
- {id: 4, label: LEG_A, length: 0.29569138604661466, volume: 0.24151170669276517,
  height: 0.26710616049102065}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
