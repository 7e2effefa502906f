id: syn-1740
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1731676772764989, volume: 0.08704605016847622, height: 0.628254374733248}
- {id: 1, label: LOWBODY, length: 0.05134020283256556, volume: 0.025552227630101083,
  height: 0.7549295774647886}
- {id: 2, label: UNLABELED, length: 0.009812434399049571, volume: 0.008517409210033695,
  height: 0.7746478873239436}
- {id: 3, label: HEAD, length: 0.06396874963764786, volume: 0.10557843504305502, height: 0.9080594679186229}
- {id: 4, label: LEG_B, length: 0.22061169741121137, volume: 0.23043803818794456,
  height: 0.3789226587595751}
- {id: 5, label: LOWBODY, length: 0.06649808079909991, volume: 0.16632347435417447,
  height: 0.6824279007377598}
- {id: 6, label: BODY, length: 0.017108333599468842, volume: 0.017128416323474352,
  height: 0.7981220657276994}
- {id: 7, label: ARM_A, length: 0.16152050560236167, volume: 0.08854361662298764,
  height: 0.9498138254816252}
- {id: 8, label: LEG_A, length: 0.2359723184420963, volume: 0.27087233245975284, height: 0.2713015682748976}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
