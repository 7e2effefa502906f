id: syn-0539
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1942842644664029, volume: 0.10403587443946188, height: 0.8338235294117646}
- {id: 1, label: LEG_B, length: 0.22923454627114384, volume: 0.23609865470852018,
  height: 0.36835585585585584}
- {id: 2, label: BODY, length: 0.07203466491121216, volume: 0.1734304932735426, height: 0.6190476190476188}
- {id: 3, label: HEAD, length: 0.0867014232082724, volume: 0.1219730941704036, height: 0.8179687499999999}
- {id: 4, label: LEG_A, length: 0.25878572837912317, volume: 0.25874439461883414,
  height: 0.24024822695035447}
- {id: 5, label: ARM_A, length: 0.15895937276384553, volume: 0.10571748878923767,
  height: 0.6949999999999998}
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
