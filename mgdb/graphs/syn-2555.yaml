id: syn-2555
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.18942839373859433, volume: 0.12118974791688639,
  height: 0.9014857881136952}
- {id: 1, label: LEG_B, length: 0.23853049325724462, volume: 0.25682944837042504,
  height: 0.26421188630490955}
- {id: 2, label: BODY, length: 0.07017170316858973, volume: 0.1821537812467039, height: 0.6634746922024625}
- {id: 3, label: HEAD, length: 0.07391052283973235, volume: 0.07826178673135745, height: 0.8714090287277702}
- {id: 4, label: LEG_A, length: 0.23853049325724457, volume: 0.24607108954751605,
  height: 0.26421188630490955}
- {id: 5, label: ARM_A, length: 0.18942839373859435, volume: 0.11549414618711105,
  height: 0.9014857881136952}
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
