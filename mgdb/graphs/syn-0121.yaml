id: syn-0121
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1780879493364986, volume: 0.10218068535825546, height: 0.7316468253968255}
- {id: 1, label: LEG_B, length: 0.23691407058703776, volume: 0.23037383177570098,
  height: 0.2643405600722674}
- {id: 2, label: BODY, length: 0.08742082331216969, volume: 0.22165109034267916, height: 0.6669389978213508}
- {id: 3, label: LEG_A, length: 0.2446933885430714, volume: 0.24485981308411217, height: 0.2534979423868312}
- {id: 4, label: HEAD, length: 0.07436644504743327, volume: 0.10358255451713397, height: 0.901851851851852}
- {id: 5, label: ARM_A, length: 0.1785173231737891, volume: 0.09735202492211839, height: 0.7316468253968255}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
