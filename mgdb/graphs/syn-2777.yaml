id: syn-2777
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1683645197227628, volume: 0.10277148711312413, height: 0.6287878787878788}
- {id: 1, label: LEG_B, length: 0.25144746159891684, volume: 0.24522808152701392,
  height: 0.22307312252964423}
- {id: 2, label: BODY, length: 0.07558318760690541, volume: 0.1848377008519357, height: 0.5404829545454545}
- {id: 3, label: HEAD, length: 0.08276924117902162, volume: 0.11905532190229699, height: 0.7436868686868686}
- {id: 4, label: LEG_A, length: 0.23116270711573167, volume: 0.2526690391459075, height: 0.23839458413926506}
- {id: 5, label: ARM_A, length: 0.19067288277666167, volume: 0.09543836945972177,
  height: 0.8244949494949493}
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
