id: syn-1832
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17669883352825413, volume: 0.10895607529948657,
  height: 0.80061115355233}
- {id: 1, label: LEG_B, length: 0.24757964395698953, volume: 0.25090321353869555,
  height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.0657086288520468, volume: 0.17142042213348543, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.08613425168839571, volume: 0.12074538885719718, height: 0.8888888888888888}
- {id: 4, label: LEG_A, length: 0.24717980844605955, volume: 0.24139570260505797,
  height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.1766988335282541, volume: 0.1065791975660772, height: 0.80061115355233}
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
