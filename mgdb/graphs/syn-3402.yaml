id: syn-3402
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16255771506774244, volume: 0.11042392218085746,
  height: 0.7466849565614997}
- {id: 1, label: LEG_B, length: 0.23811110730631016, volume: 0.24564669148552903,
  height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.07822638447884454, volume: 0.1682478683799688, height: 0.655047204066812}
- {id: 3, label: HEAD, length: 0.09895847016339815, volume: 0.12489492013930587, height: 0.8882391163092918}
- {id: 4, label: LEG_A, length: 0.25958860791596233, volume: 0.24150354269244625,
  height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.16255771506774244, volume: 0.10928305512189264,
  height: 0.7466849565614997}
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
