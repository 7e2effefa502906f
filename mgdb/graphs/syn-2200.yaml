id: syn-2200
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18166165275494148, volume: 0.10938700261176831,
  height: 0.8388888888888889}
- {id: 1, label: LEG_B, length: 0.24992367830407897, volume: 0.2536487939775695, height: 0.23958333333333334}
- {id: 2, label: BODY, length: 0.08001627408331671, volume: 0.169995390997081, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.08530990079592944, volume: 0.12451989552926718, height: 0.777124183006536}
- {id: 4, label: LEG_A, length: 0.22142684130679183, volume: 0.23544323244738055,
  height: 0.40583333333333327}
- {id: 5, label: ARM_A, length: 0.18166165275494145, volume: 0.10700568443693348,
  height: 0.8388888888888889}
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
