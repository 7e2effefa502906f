id: syn-1301
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.3044421454153137, volume: 0.23791919725376284, height: 0.2631857937980387}
- {id: 1, label: BODY_ARM, length: 0.10914297310665252, volume: 0.28320570372326376,
  height: 0.6883116883116883}
- {id: 2, label: HEAD_UPARM, length: 0.0909524775888771, volume: 0.153683654607869,
  height: 0.9025974025974025}
- {id: 3, label: LEG_A, length: 0.3000283910838405, volume: 0.22643253234750463, height: 0.2631857937980387}
- {id: 4, label: ARM_A, length: 0.19543401280531622, volume: 0.09875891206759967,
  height: 0.8480913026367572}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
