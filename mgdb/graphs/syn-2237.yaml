id: syn-2237
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17435775855877086, volume: 0.09972949886104784,
  height: 0.7792929292929293}
- {id: 1, label: LEG_B, length: 0.19175857238323893, volume: 0.26146070615034167,
  height: 0.277027027027027}
- {id: 2, label: LOWBODY, length: 0.05828672281810222, volume: 0.07118451025056949,
  height: 0.582051282051282}
- {id: 3, label: UNLABELED, length: 0.01138119057352097, volume: 0.0024914578587699318,
  height: 0.5}
- {id: 4, label: BODY, length: 0.04926265399033384, volume: 0.0753132118451025, height: 0.6015151515151514}
- {id: 5, label: HEAD, length: 0.14294543298128623, volume: 0.1399487471526196, height: 0.8955555555555555}
- {id: 6, label: LEG_A, length: 0.19470424125960745, volume: 0.24957289293849658,
  height: 0.277027027027027}
- {id: 7, label: ARM_A, length: 0.17730342743513938, volume: 0.1002989749430524, height: 0.7792929292929293}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
