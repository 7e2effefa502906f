id: syn-1311
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1603583080548244, volume: 0.07428115015974442, height: 0.7993297025555092}
- {id: 1, label: BODY, length: 0.015659825902616015, volume: 0.020766773162939296,
  height: 0.7907647907647908}
- {id: 2, label: HEAD, length: 0.07991672415575875, volume: 0.1080937167199148, height: 0.9025974025974025}
- {id: 3, label: LOWBODY, length: 0.07889859468402888, volume: 0.21472310969116082,
  height: 0.6628469569646038}
- {id: 4, label: LEG_B, length: 0.24928083843007917, volume: 0.24494142705005323,
  height: 0.26195081514230445}
- {id: 5, label: ARM_A, length: 0.17039650938616177, volume: 0.10223642172523961,
  height: 0.6926406926406926}
- {id: 6, label: LEG_A, length: 0.24548919938653102, volume: 0.23495740149094782,
  height: 0.2670807453416149}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
