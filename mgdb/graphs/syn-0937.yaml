id: syn-0937
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.19414081074830292, volume: 0.1053072859897711, height: 0.7565453384418903}
- {id: 1, label: LEG_B, length: 0.17195786530636012, volume: 0.08711327240714346,
  height: 0.1385327635327635}
- {id: 2, label: BODY, length: 0.08647967397635085, volume: 0.1474805064140186, height: 0.7015817901234569}
- {id: 3, label: HEAD_UPARM, length: 0.10302640324325678, volume: 0.1798440513121489,
  height: 0.8955439814814815}
- {id: 4, label: BODY_LEGS, length: 0.13946833394869326, volume: 0.29529638635029765,
  height: 0.46517255892255893}
- {id: 5, label: LEG_A, length: 0.16157214678866724, volume: 0.07914815125345855,
  height: 0.14185185185185184}
- {id: 6, label: LOWARM_A, length: 0.14335476598836874, volume: 0.10581034627316174,
  height: 0.5979532163742689}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
