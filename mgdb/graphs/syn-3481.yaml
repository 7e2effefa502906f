id: syn-3481
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.12283826805680909, volume: 0.10903444381705253,
  height: 0.636029411764706}
- {id: 1, label: LEG_B, length: 0.27254175824007276, volume: 0.2711462450592886, height: 0.2473323170731707}
- {id: 2, label: BODY, length: 0.06304354719054252, volume: 0.06725014116318466, height: 0.5716145833333334}
- {id: 3, label: HEAD_UPARM, length: 0.1397792977442824, volume: 0.2053077357425184,
  height: 0.8430059523809523}
- {id: 4, label: LEG_A, length: 0.283311109422556, volume: 0.26386222473179, height: 0.2511160714285714}
- {id: 5, label: ARM_A, length: 0.1184860193457372, volume: 0.08339920948616603, height: 0.6397058823529412}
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
