id: syn-0167
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.21195499007760363, volume: 0.09409652550427712,
  height: 0.7410714285714287}
- {id: 1, label: BODY_ARM, length: 0.09254001904174906, volume: 0.2286408279649382,
  height: 0.6845238095238095}
- {id: 2, label: LEG_B, length: 0.29613061041954203, volume: 0.25704931882986587,
  height: 0.27050264550264547}
- {id: 3, label: HEAD_UPARM, length: 0.10324377004156308, volume: 0.17161263068961877,
  height: 0.8928571428571429}
- {id: 4, label: LEG_A, length: 0.29613061041954203, volume: 0.2486006970113, height: 0.27050264550264547}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
