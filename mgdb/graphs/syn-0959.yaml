id: syn-0959
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.18268410764791326, volume: 0.09556737588652482,
  height: 0.8559046587215603}
- {id: 1, label: BODY, length: 0.10781242445800007, volume: 0.03404255319148936, height: 0.7680198840099419}
- {id: 2, label: BODY_LEGS, length: 0.3460218748353119, volume: 0.6306737588652482,
  height: 0.37374245472837014}
- {id: 3, label: HEAD, length: 0.18079748541086157, volume: 0.1453014184397163, height: 0.9285714285714284}
- {id: 4, label: ARM_A, length: 0.18268410764791324, volume: 0.09441489361702128,
  height: 0.8559046587215603}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
