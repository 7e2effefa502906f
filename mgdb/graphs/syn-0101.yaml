id: syn-0101
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.2113865869683806, volume: 0.10838414634146343, height: 0.8338488731771982}
- {id: 1, label: BODY_LEGS, length: 0.2045768017573441, volume: 0.5547256097560976,
  height: 0.5414764079147641}
- {id: 2, label: LEG_B, length: 0.15438747889203044, volume: 0.07728658536585366,
  height: 0.14358193810248604}
- {id: 3, label: HEAD, length: 0.08680582195975296, volume: 0.11493902439024391, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.14857228582369564, volume: 0.0649390243902439, height: 0.14554794520547948}
- {id: 5, label: ARM_A, length: 0.1942710245987964, volume: 0.07972560975609758, height: 0.7684075342465754}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
