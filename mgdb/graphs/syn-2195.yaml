id: syn-2195
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1944640329260582, volume: 0.10023526056890283, height: 0.6650273224043716}
- {id: 1, label: LEG_B, length: 0.2233785028334627, volume: 0.269052541527055, height: 0.27739430543572047}
- {id: 2, label: BODY, length: 0.06937572160170394, volume: 0.14750124759392602, height: 0.5995316159250585}
- {id: 3, label: HEAD, length: 0.09515446857698308, volume: 0.12055321879232908, height: 0.8678881388621025}
- {id: 4, label: LEG_A, length: 0.22316324113573377, volume: 0.26299279960076993,
  height: 0.27381479840496237}
- {id: 5, label: ARM_A, length: 0.1944640329260583, volume: 0.09966493191701718, height: 0.6650273224043716}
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
