id: syn-4448
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.13943885353374624, volume: 0.09392196098049023,
  height: 0.6936245572609209}
- {id: 1, label: HEAD, length: 0.09218562494528341, volume: 0.12931465732866432, height: 0.908225108225108}
- {id: 2, label: BODY, length: 0.08653076434536928, volume: 0.1499499749874937, height: 0.7087198515769945}
- {id: 3, label: LEG_B, length: 0.16247021138950593, volume: 0.08279139569784891,
  height: 0.15182436611008038}
- {id: 4, label: ARM_A, length: 0.1533812524369912, volume: 0.11618309154577286, height: 0.6961038961038961}
- {id: 5, label: LOWBODY, length: 0.04759608312250235, volume: 0.03651825912956477,
  height: 0.5779220779220778}
- {id: 6, label: BODY_LEGS, length: 0.1426684973335469, volume: 0.308904452226113,
  height: 0.48014304536043656}
- {id: 7, label: LEG_A, length: 0.17572871289305472, volume: 0.08241620810405201,
  height: 0.1470368711748022}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [3, 7]
- [5, 6]
- [6, 7]
