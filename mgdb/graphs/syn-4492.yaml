id: syn-4492
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1275
nodes:
- {id: 0, label: LEG_A, length: 0.10030977977755214, volume: 0.033274662643533646,
  height: 0.09272183449651047}
- {id: 1, label: LEG_B, length: 0.13479133398917997, volume: 0.13108708406671696,
  height: 0.41525423728813554}
- {id: 2, label: BODY_LEGS, length: 0.10055552514839748, volume: 0.27918866817534155,
  height: 0.7372881355932203}
- {id: 3, label: LEG_A, length: 0.20422559521322603, volume: 0.17475484033190847,
  height: 0.37955829481253217}
- {id: 4, label: ARM_B, length: 0.16073732542674876, volume: 0.1299136702707233, height: 0.8135593220338982}
- {id: 5, label: BODY, length: 0.055026865732468754, volume: 0.07157824155561143,
  height: 0.9131355932203391}
- {id: 6, label: HEAD, length: 0.05766666704811899, volume: 0.11231246333081887, height: 0.9813559322033898}
- {id: 7, label: ARM_A, length: 0.18668690766430796, volume: 0.06789036962534574,
  height: 0.893931109896118}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
