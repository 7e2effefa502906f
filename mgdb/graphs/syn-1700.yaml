id: syn-1700
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: BODY_ARM, length: 0.08932775910820571, volume: 0.2051085812685354,
  height: 0.6688311688311689}
- {id: 1, label: LEG_B, length: 0.29527260854457255, volume: 0.2455754328900794, height: 0.26785714285714285}
- {id: 2, label: HEAD_UPARM, length: 0.11013178298483148, volume: 0.19515928441595715,
  height: 0.8831168831168832}
- {id: 3, label: LEG_A, length: 0.2947890370631607, volume: 0.24433177078350715, height: 0.26785714285714285}
- {id: 4, label: ARM_A, length: 0.21047881229922955, volume: 0.10982493064192099,
  height: 0.8414820473644005}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
