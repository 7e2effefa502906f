id: syn-0193
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.2875503375788327, volume: 0.2511855476100866, height: 0.2673334848829279}
- {id: 1, label: BODY_ARM, length: 0.09818048238213196, volume: 0.24531426420775312,
  height: 0.6807228915662652}
- {id: 2, label: HEAD_UPARM, length: 0.1012551529719829, volume: 0.165826119683854,
  height: 0.9029803424223208}
- {id: 3, label: LEG_A, length: 0.2875503375788327, volume: 0.2389160707564923, height: 0.26710616049102065}
- {id: 4, label: ARM_A, length: 0.22546368948821977, volume: 0.09875799774181408,
  height: 0.8450946643717727}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
