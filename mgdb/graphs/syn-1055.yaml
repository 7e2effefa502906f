id: syn-1055
topology: ARM*2+BODY+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2631056170907108, volume: 0.18946815955213436, height: 0.7177251971772519}
- {id: 1, label: BODY, length: 0.10021151668922931, volume: 0.13234779566130161, height: 0.6712328767123288}
- {id: 2, label: HEAD, length: 0.10878229967657227, volume: 0.11782715185444369, height: 0.896404109589041}
- {id: 3, label: BODY_LEGS, length: 0.265357417507575, volume: 0.3760496850944717,
  height: 0.2677756033920417}
- {id: 4, label: ARM_A, length: 0.26254314903591247, volume: 0.18430720783764873,
  height: 0.7177251971772519}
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
