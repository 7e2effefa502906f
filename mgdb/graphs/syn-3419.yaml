id: syn-3419
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2142115427692297, volume: 0.11374151294838672, height: 0.6480117820324005}
- {id: 1, label: BODY_LEGS, length: 0.40978445562966115, volume: 0.6522862464699873,
  height: 0.30579138872043665}
- {id: 2, label: HEAD, length: 0.12720599232386434, volume: 0.12491738268341046, height: 0.7623440043407488}
- {id: 3, label: ARM_A, length: 0.24879800927724482, volume: 0.10905485789821547,
  height: 0.8298969072164948}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
