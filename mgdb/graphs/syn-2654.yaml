id: syn-2654
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16400002644072853, volume: 0.10439501968713417,
  height: 0.7674516400336414}
- {id: 1, label: BODY, length: 0.08064721722132716, volume: 0.18463339363626688, height: 0.6836441893830705}
- {id: 2, label: HEAD, length: 0.07993659202354628, volume: 0.1115249547727998, height: 0.9017216642754663}
- {id: 3, label: LEG_B, length: 0.23853318062487533, volume: 0.2522081515377248, height: 0.4124661246612466}
- {id: 4, label: ARM_A, length: 0.18257628234084286, volume: 0.1007768436735128, height: 0.7538109756097562}
- {id: 5, label: LEG_A, length: 0.25430670134867983, volume: 0.24646163669256144,
  height: 0.27059364933271973}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
