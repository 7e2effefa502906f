id: syn-3610
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2238931057309065, volume: 0.21864681515278864, height: 0.38895582329317274}
- {id: 1, label: ARM_B, length: 0.15402353269089344, volume: 0.10181905505193012,
  height: 0.6767840593141797}
- {id: 2, label: HEAD, length: 0.09338084771639789, volume: 0.15080746833163236, height: 0.8965863453815262}
- {id: 3, label: BODY, length: 0.08145604449253135, volume: 0.15831182085609655, height: 0.6693022088353414}
- {id: 4, label: LEG_A, length: 0.2572445470394695, volume: 0.2706970042624723, height: 0.2723200494284831}
- {id: 5, label: ARM_A, length: 0.19000192232980126, volume: 0.09971783634508016,
  height: 0.8176824946846207}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
