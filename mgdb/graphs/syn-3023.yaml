id: syn-3023
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.26471159627674107, volume: 0.453392211963067,
  height: 0.7974683544303797}
- {id: 1, label: LOWARM_A, length: 0.09288177031874587, volume: 0.07282215977519069,
  height: 0.5780590717299579}
- {id: 2, label: BODY_LEGS, length: 0.15404922680217487, volume: 0.2818145323163388,
  height: 0.47426160337552736}
- {id: 3, label: LEG_A, length: 0.2714496030566091, volume: 0.1014050582095544, height: 0.14457681806899977}
- {id: 4, label: LEG_B, length: 0.21690780354572894, volume: 0.09056603773584905,
  height: 0.19004219409282702}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
