id: syn-3100
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.2173152207139866, volume: 0.11148909850007731, height: 0.7484939759036144}
- {id: 1, label: LEG_B, length: 0.2742639749797497, volume: 0.24292562239059842, height: 0.46865723764623707}
- {id: 2, label: LOWARM_A, length: 0.09783782937335861, volume: 0.20318540281428793,
  height: 0.6862745098039216}
- {id: 3, label: HEAD_UPARM, length: 0.10378185417185203, volume: 0.1867171795268285,
  height: 0.891566265060241}
- {id: 4, label: LEG_A, length: 0.3068011207610531, volume: 0.2556826967682078, height: 0.26786390846404484}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
