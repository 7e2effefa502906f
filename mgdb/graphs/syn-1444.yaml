id: syn-1444
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2380837156389868, volume: 0.09226266225502672, height: 0.8125996810207338}
- {id: 1, label: BODY_LEGS, length: 0.4279326946112585, volume: 0.7164672944769661,
  height: 0.3771929824561402}
- {id: 2, label: HEAD, length: 0.09102801568024473, volume: 0.10027996945787732, height: 0.9135338345864662}
- {id: 3, label: ARM_A, length: 0.2429555740695099, volume: 0.0909900738101298, height: 0.812200956937799}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
