id: syn-0219
topology: BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
nodes:
- {id: 0, label: LEG_B, length: 0.259228858866087, volume: 0.17474866942637493, height: 0.7168949771689498}
- {id: 1, label: BODY, length: 0.11255950628734762, volume: 0.18258426966292135, height: 0.6643835616438356}
- {id: 2, label: HEAD, length: 0.09576672400225605, volume: 0.10127143701951508, height: 0.9031963470319636}
- {id: 3, label: BODY_LEGS, length: 0.27321605197822224, volume: 0.3718214074512123,
  height: 0.23638101306148449}
- {id: 4, label: LEG_A, length: 0.25922885886608704, volume: 0.16957421643997636,
  height: 0.7168949771689498}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
