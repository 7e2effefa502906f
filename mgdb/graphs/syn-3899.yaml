id: syn-3899
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1830
nodes:
- {id: 0, label: LEG_B, length: 0.2246169308006205, volume: 0.23595041322314048, height: 0.2692307692307692}
- {id: 1, label: LEG_A, length: 0.24702204338485736, volume: 0.25330578512396695,
  height: 0.261478831246273}
- {id: 2, label: BODY, length: 0.08427898085592919, volume: 0.20041322314049587, height: 0.6227964743589745}
- {id: 3, label: HEAD_UPARM, length: 0.2895560478115504, volume: 0.2318181818181818,
  height: 0.8483333333333333}
- {id: 4, label: ARM_A, length: 0.15452599714704252, volume: 0.07851239669421486,
  height: 0.8581433998100665}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
