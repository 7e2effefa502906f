id: syn-3091
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1892202386544206, volume: 0.10183727034120736, height: 0.7204391891891893}
- {id: 1, label: LEG_B, length: 0.27613711158530563, volume: 0.24814398200224974,
  height: 0.2594594594594595}
- {id: 2, label: BODY, length: 0.025998922371438925, volume: 0.029471316085489314,
  height: 0.7432432432432432}
- {id: 3, label: HEAD_UPARM, length: 0.08839528046103898, volume: 0.16385451818522687,
  height: 0.8851351351351352}
- {id: 4, label: LEG_A, length: 0.2517267269265621, volume: 0.22879640044994376, height: 0.27544565842438196}
- {id: 5, label: LOWBODY, length: 0.07672382574045358, volume: 0.13700787401574804,
  height: 0.6216216216216216}
- {id: 6, label: ARM_A, length: 0.09179789426078028, volume: 0.09088863892013499,
  height: 0.6875993640699523}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
