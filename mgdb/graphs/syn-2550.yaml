id: syn-2550
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.2904462779875249, volume: 0.2555614127569847, height: 0.27050264550264547}
- {id: 1, label: BODY_ARM, length: 0.09076368044995928, volume: 0.2231945176594623,
  height: 0.6845238095238095}
- {id: 2, label: HEAD_UPARM, length: 0.10126196914087428, volume: 0.17975751186083289,
  height: 0.8928571428571429}
- {id: 3, label: LEG_A, length: 0.290446277987525, volume: 0.24944649446494466, height: 0.27050264550264547}
- {id: 4, label: ARM_A, length: 0.22708179443411644, volume: 0.09204006325777543,
  height: 0.8394383394383396}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
