id: syn-1369
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24732993385922777, volume: 0.22564652284604048,
  height: 0.2803030303030303}
- {id: 1, label: LOWBODY, length: 0.08720953870744301, volume: 0.22162669167894947,
  height: 0.68882098293863}
- {id: 2, label: ARM_B, length: 0.14542479513874318, volume: 0.08696234758140156,
  height: 0.8013296227581941}
- {id: 3, label: LEG_A, length: 0.2583773145027896, volume: 0.24936352673187723, height: 0.3426097711811998}
- {id: 4, label: BODY, length: 0.014222544074259448, volume: 0.011791504756800212,
  height: 0.8167388167388167}
- {id: 5, label: HEAD, length: 0.06811273277520895, volume: 0.10786546965027469, height: 0.9155844155844155}
- {id: 6, label: ARM_A, length: 0.17932314094232812, volume: 0.0967439367546563, height: 0.7548701298701299}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
