id: syn-2142
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.01989561402636105, volume: 0.0016032982134677048,
  height: 0.9753086419753086}
- {id: 1, label: UNLABELED, length: 0.018394404723236772, volume: 0.000992517941670484,
  height: 0.9907407407407407}
- {id: 2, label: ARM_B, length: 0.18025282168558937, volume: 0.11009314399144907,
  height: 0.8825289936401047}
- {id: 3, label: LEG_B, length: 0.22401410249796233, volume: 0.2504199114368606, height: 0.39126305792972466}
- {id: 4, label: BODY, length: 0.07993337674032595, volume: 0.16788822721026112, height: 0.6427983539094649}
- {id: 5, label: LEG_A, length: 0.2360688072587277, volume: 0.23744083066116964, height: 0.2777777777777777}
- {id: 6, label: HEAD, length: 0.08257180063700092, volume: 0.12788211940754313, height: 0.8511256354393608}
- {id: 7, label: ARM_A, length: 0.15886907243079604, volume: 0.10367995113757826,
  height: 0.6445295870583226}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
