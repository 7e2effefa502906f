id: syn-4574
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1095
nodes:
- {id: 0, label: ARM_A, length: 0.14953375235973962, volume: 0.11342470567562819,
  height: 0.7768707482993197}
- {id: 1, label: LEG_A, length: 0.25293919391869807, volume: 0.15603584607274645,
  height: 0.2109022556390977}
- {id: 2, label: BODY_LEGS, length: 0.0703266146781879, volume: 0.13916710595677387,
  height: 0.5428571428571429}
- {id: 3, label: BODY_ARM, length: 0.09790992149751909, volume: 0.1656123704094184,
  height: 0.7142857142857143}
- {id: 4, label: HEAD_UPARM, length: 0.095286746988317, volume: 0.1871375856615709,
  height: 0.9071428571428573}
- {id: 5, label: LEG_B, length: 0.23582645559417534, volume: 0.15770514848005623,
  height: 0.23183673469387756}
- {id: 6, label: LOWARM_A, length: 0.09817731496336282, volume: 0.08091723774380602,
  height: 0.6275510204081632}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
