id: syn-0628
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.19179081618130345, volume: 0.11405049396267837,
  height: 0.8072088444646374}
- {id: 1, label: LEG_B, length: 0.24307410251546555, volume: 0.23106476399560924,
  height: 0.41504885166857}
- {id: 2, label: BODY, length: 0.07509260498856517, volume: 0.1735455543358946, height: 0.6971830985915494}
- {id: 3, label: HEAD_UPARM, length: 0.2189684628166452, volume: 0.2274423710208562,
  height: 0.9450577337901283}
- {id: 4, label: LEG_A, length: 0.27107401349802046, volume: 0.25389681668496156,
  height: 0.2765870585833842}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
