id: syn-2956
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026966854789896393, volume: 0.0028910529519172246,
  height: 0.9551539491298529}
- {id: 1, label: ARM_B, length: 0.15327002874405632, volume: 0.08909007912355446,
  height: 0.9010709504685409}
- {id: 2, label: UNLABELED, length: 0.020265899391342455, volume: 0.0013694461351186854,
  height: 0.9568273092369478}
- {id: 3, label: LEG_B, length: 0.2285335643061133, volume: 0.2353164942178941, height: 0.2900490852298082}
- {id: 4, label: HEAD, length: 0.08317342822809201, volume: 0.1297930614729154, height: 0.8969210174029452}
- {id: 5, label: BODY, length: 0.08672055567955649, volume: 0.2161442483262325, height: 0.6688978134761268}
- {id: 6, label: ARM_A, length: 0.15713829008841013, volume: 0.09388314059646988,
  height: 0.7898259705488622}
- {id: 7, label: LEG_A, length: 0.22303099705794702, volume: 0.23075167376749847,
  height: 0.25545318529018035}
- {id: 8, label: UNLABELED, length: 0.020900381714585924, volume: 0.0007608034083992697,
  height: 0.7359437751004017}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 8]
