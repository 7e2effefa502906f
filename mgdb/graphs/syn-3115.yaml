id: syn-3115
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.24906145147243441, volume: 0.2647621748068335, height: 0.25704045058883773}
- {id: 1, label: ARM_A, length: 0.18700430272687177, volume: 0.1146948323527327, height: 0.754969045291626}
- {id: 2, label: BODY, length: 0.0648993559163194, volume: 0.15191039909264906, height: 0.6209677419354838}
- {id: 3, label: LEG_A, length: 0.26199388817668945, volume: 0.2561848727582052, height: 0.2552541544477027}
- {id: 4, label: HEAD_UPARM, length: 0.23704100170768494, volume: 0.21244772098957965,
  height: 0.9274818704676169}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
