id: syn-0952
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17827963559240842, volume: 0.1079655354316863, height: 0.823221300742034}
- {id: 1, label: BODY, length: 0.08149195763594279, volume: 0.19307191841040972, height: 0.5514240506329113}
- {id: 2, label: HEAD, length: 0.07262396989725689, volume: 0.11649375769298399, height: 0.758649789029536}
- {id: 3, label: LEG_B, length: 0.25319523126459753, volume: 0.2531211535080007, height: 0.2266131522074714}
- {id: 4, label: ARM_A, length: 0.17827963559240842, volume: 0.10866889396870054,
  height: 0.823221300742034}
- {id: 5, label: LEG_A, length: 0.23612957001738613, volume: 0.22067874098821874,
  height: 0.23865390552639698}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
