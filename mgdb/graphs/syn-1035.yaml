id: syn-1035
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.024679181255366667, volume: 0.001188734455010973,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.024157637540948098, volume: 0.001005852231163131,
  height: 0.5743243243243243}
- {id: 2, label: ARM_A, length: 0.19241044673017357, volume: 0.11091806876371617,
  height: 0.7432432432432433}
- {id: 3, label: LOWARM_A, length: 0.09634218120134061, volume: 0.19147768836869059,
  height: 0.6824324324324325}
- {id: 4, label: HEAD_UPARM, length: 0.10847830746475196, volume: 0.18480248719824433,
  height: 0.891891891891892}
- {id: 5, label: LEG_B, length: 0.31121262127317034, volume: 0.2970007315288954, height: 0.29054054054054057}
- {id: 6, label: LEG_A, length: 0.2427196245342487, volume: 0.21360643745427946, height: 0.44777209642074517}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
