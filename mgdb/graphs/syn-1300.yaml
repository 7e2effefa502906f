id: syn-1300
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.2231186440134112, volume: 0.09680836975235067, height: 0.7357954545454546}
- {id: 1, label: LEG_B, length: 0.29254829573814367, volume: 0.23745199311349488,
  height: 0.2631857937980387}
- {id: 2, label: BODY_ARM, length: 0.10487900987094789, volume: 0.2778439941729572,
  height: 0.6883116883116883}
- {id: 3, label: HEAD_UPARM, length: 0.09114707380926633, volume: 0.15997881075354256,
  height: 0.9025974025974025}
- {id: 4, label: LEG_A, length: 0.28830697656823084, volume: 0.2279168322076546, height: 0.2631857937980387}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
