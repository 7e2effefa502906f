id: syn-1785
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.218168764640922, volume: 0.09714604443618109, height: 0.1743243243243242}
- {id: 1, label: ARM_A, length: 0.24685316980590355, volume: 0.1107186018406619, height: 0.6728603603603602}
- {id: 2, label: BODY_LEGS, length: 0.21003801563317764, volume: 0.553685971925258,
  height: 0.5744650900900901}
- {id: 3, label: LEG_B, length: 0.2168069969361428, volume: 0.09770382076787208, height: 0.16521360069747165}
- {id: 4, label: HEAD_UPARM, length: 0.10813305298385402, volume: 0.14074556103002697,
  height: 0.8980855855855856}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
