id: syn-2697
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16456508327501518, volume: 0.10691003911342895,
  height: 0.6292020373514432}
- {id: 1, label: HEAD, length: 0.08083804807684847, volume: 0.1084311169056932, height: 0.7787134502923978}
- {id: 2, label: LOWBODY, length: 0.08304026828625137, volume: 0.18915688830943073,
  height: 0.5890608875128999}
- {id: 3, label: BODY, length: 0.013766083525299703, volume: 0.010321599304650153,
  height: 0.6865497076023391}
- {id: 4, label: LEG_B, length: 0.2571321739572521, volume: 0.25130378096479794, height: 0.22840755735492577}
- {id: 5, label: ARM_A, length: 0.16789837467874646, volume: 0.08572359843546284,
  height: 0.8525105868118573}
- {id: 6, label: LEG_A, length: 0.23275996820058667, volume: 0.24815297696653632,
  height: 0.3974415204678362}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
