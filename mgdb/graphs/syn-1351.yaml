id: syn-1351
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16918342580417114, volume: 0.1031187790311878, height: 0.6956168831168831}
- {id: 1, label: LEG_B, length: 0.25263806193852695, volume: 0.24618447246184474,
  height: 0.2707359307359307}
- {id: 2, label: BODY, length: 0.07524909568052081, volume: 0.20769741207697412, height: 0.6756132756132757}
- {id: 3, label: HEAD, length: 0.08325221309494099, volume: 0.11134704711347047, height: 0.8953399541634834}
- {id: 4, label: ARM_A, length: 0.14849923391599354, volume: 0.09807564698075646,
  height: 0.7114552114552114}
- {id: 5, label: LEG_A, length: 0.2332166716895493, volume: 0.2301260783012608, height: 0.27959721437982304}
- {id: 6, label: UNLABELED, length: 0.017622114664317762, volume: 0.0017252820172528203,
  height: 0.527056277056277}
- {id: 7, label: UNLABELED, length: 0.020339183211979455, volume: 0.0017252820172528203,
  height: 0.527056277056277}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
