id: syn-1843
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16489288666542162, volume: 0.11475730051762868,
  height: 0.6334753971328941}
- {id: 1, label: HEAD, length: 0.09268772419443301, volume: 0.1207149135657779, height: 0.7752808988764044}
- {id: 2, label: LOWBODY, length: 0.07231470969337861, volume: 0.16808282058794805,
  height: 0.5842696629213484}
- {id: 3, label: BODY, length: 0.012242774965605698, volume: 0.012696552397695087,
  height: 0.6741573033707865}
- {id: 4, label: ARM_A, length: 0.16435146110462479, volume: 0.09278249829084871,
  height: 0.842696629213483}
- {id: 5, label: LEG_B, length: 0.2632879911773524, volume: 0.25393104795390176, height: 0.22868473231989425}
- {id: 6, label: LEG_A, length: 0.23022245219918377, volume: 0.23703486668619983,
  height: 0.395456765999023}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
