id: syn-0986
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1727559404914944, volume: 0.10845604444052552, height: 0.8363715277777778}
- {id: 1, label: LEG_B, length: 0.21262978572267643, volume: 0.2334009346618464, height: 0.42181069958847744}
- {id: 2, label: BODY, length: 0.06501630561782024, volume: 0.15624724451106606, height: 0.680911680911681}
- {id: 3, label: HEAD, length: 0.14401860848455, volume: 0.14540164006701348, height: 0.9267241379310346}
- {id: 4, label: LEG_A, length: 0.23282341919196453, volume: 0.2540340357993122, height: 0.27942386831275706}
- {id: 5, label: ARM_A, length: 0.1727559404914944, volume: 0.10246010052023631, height: 0.8363715277777778}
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
