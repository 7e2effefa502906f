id: syn-2178
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2042657269731704, volume: 0.4978498679743493,
  height: 0.5194805194805194}
- {id: 1, label: ARM_B, length: 0.1914486748856578, volume: 0.12825348924933988, height: 0.8398268398268397}
- {id: 2, label: HEAD, length: 0.10005906842350715, volume: 0.13029045643153528, height: 0.9016354016354016}
- {id: 3, label: BODY, length: 0.015498098783039859, volume: 0.01991701244813278,
  height: 0.7691197691197691}
- {id: 4, label: LEG_B, length: 0.13048355119635827, volume: 0.07250094304036213,
  height: 0.14015151515151514}
- {id: 5, label: LEG_A, length: 0.14700742608111145, volume: 0.07159562429271973,
  height: 0.13350649350649352}
- {id: 6, label: ARM_A, length: 0.21123745365715524, volume: 0.07959260656356093,
  height: 0.7694495980210267}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
