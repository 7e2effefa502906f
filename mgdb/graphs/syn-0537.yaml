id: syn-0537
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19345221118911, volume: 0.103238181202753, height: 0.8338235294117646}
- {id: 1, label: LEG_B, length: 0.26749797738207687, volume: 0.2651472413404039, height: 0.251595744680851}
- {id: 2, label: BODY, length: 0.0725261368913146, volume: 0.15863703035089696, height: 0.619642857142857}
- {id: 3, label: HEAD, length: 0.08633011056736176, volume: 0.12275753130994019, height: 0.8179687499999999}
- {id: 4, label: LEG_A, length: 0.22483351039650928, volume: 0.2421302042197901, height: 0.41406249999999994}
- {id: 5, label: ARM_A, length: 0.1553600535736275, volume: 0.10808981157621572, height: 0.6949999999999998}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
