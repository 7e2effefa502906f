id: syn-3155
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10393206995282579, volume: 0.08715563506261181,
  height: 0.6253846153846153}
- {id: 1, label: LEG_B, length: 0.24610717861037443, volume: 0.2643291592128802, height: 0.2451770451770452}
- {id: 2, label: BODY, length: 0.05517684825721162, volume: 0.1021109123434705, height: 0.576068376068376}
- {id: 3, label: UNLABELED, length: 0.01236296716874673, volume: 0.004221824686940967,
  height: 0.6769230769230768}
- {id: 4, label: HEAD_UPARM, length: 0.11011355353719916, volume: 0.1786046511627907,
  height: 0.8461538461538461}
- {id: 5, label: LEG_A, length: 0.25930747352616434, volume: 0.267262969588551, height: 0.24382284382284375}
- {id: 6, label: ARM_A, length: 0.18549546114362614, volume: 0.09495527728085869,
  height: 0.7885714285714286}
- {id: 7, label: UNLABELED, length: 0.027504447803851875, volume: 0.0013595706618962434,
  height: 0.7938461538461539}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
