id: syn-0422
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.16984611714568507, volume: 0.11509927994763257,
  height: 0.822081916788085}
- {id: 1, label: LEG_B, length: 0.2656349597528415, volume: 0.24012655465852065, height: 0.2837878333832783}
- {id: 2, label: BODY, length: 0.07685238208913929, volume: 0.1951778311149902, height: 0.6977699530516431}
- {id: 3, label: HEAD_UPARM, length: 0.2182420051570584, volume: 0.22027056513200963,
  height: 0.957264957264957}
- {id: 4, label: LEG_A, length: 0.26942453585527576, volume: 0.22932576914684705,
  height: 0.28348816302067714}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
