id: syn-4104
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_A, length: 0.2457769652946574, volume: 0.23564143853998926, height: 0.2637917637917638}
- {id: 1, label: LOWBODY, length: 0.09324240674740782, volume: 0.2317498658078368,
  height: 0.6533433886375063}
- {id: 2, label: LEG_B, length: 0.23274070901747934, volume: 0.23966720343531936,
  height: 0.2579297245963912}
- {id: 3, label: ARM_A, length: 0.16417135560366436, volume: 0.08051529790660224,
  height: 0.8854067742956632}
- {id: 4, label: BODY, length: 0.02087252369498217, volume: 0.01972624798711755, height: 0.7777777777777778}
- {id: 5, label: HEAD, length: 0.07770030609602764, volume: 0.10466988727858291, height: 0.8842866535174225}
- {id: 6, label: ARM_B, length: 0.16549573354578123, volume: 0.08803005904455179,
  height: 0.6528599605522681}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
