id: syn-2686
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.022785009591144174, volume: 0.0014291996481970099,
  height: 0.877922077922078}
- {id: 1, label: ARM_B, length: 0.1693780492468364, volume: 0.09311785400175902, height: 0.8796068796068794}
- {id: 2, label: LEG_B, length: 0.21828443635874187, volume: 0.241424802110818, height: 0.3049242424242425}
- {id: 3, label: BODY, length: 0.08097774090317285, volume: 0.20734388742304313, height: 0.7085137085137085}
- {id: 4, label: HEAD, length: 0.08803902282309964, volume: 0.11521547933157433, height: 0.9468150896722323}
- {id: 5, label: LEG_A, length: 0.2283726822390245, volume: 0.25153913808267375, height: 0.2949550449550449}
- {id: 6, label: ARM_A, length: 0.1693780492468364, volume: 0.08839050131926122, height: 0.879255879255879}
- {id: 7, label: UNLABELED, length: 0.022785009591144188, volume: 0.001539138082673703,
  height: 0.8779220779220778}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
