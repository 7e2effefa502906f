id: syn-0092
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1658050518485346, volume: 0.10963146484979869, height: 0.8806306306306304}
- {id: 1, label: BODY, length: 0.01668476939297956, volume: 0.014710436667698978,
  height: 0.7702702702702702}
- {id: 2, label: HEAD, length: 0.07248237888525555, volume: 0.06952616909259833, height: 0.8716216216216216}
- {id: 3, label: LEG_B, length: 0.23930974696942311, volume: 0.2482192629296996, height: 0.26556101556101547}
- {id: 4, label: ARM_A, length: 0.18781310238086044, volume: 0.12434190151749767,
  height: 0.9062003179650238}
- {id: 5, label: LOWBODY, length: 0.07892159999387477, volume: 0.21508206875193558,
  height: 0.6551238738738738}
- {id: 6, label: LEG_A, length: 0.23898335052907205, volume: 0.21848869619077113,
  height: 0.252047502047502}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
