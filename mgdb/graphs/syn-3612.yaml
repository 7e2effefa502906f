id: syn-3612
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose+knee_raised_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
  left_arm_pose: knee_raised_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17909439515778178, volume: 0.110119225930142, height: 0.9178433889602052}
- {id: 1, label: LEG_B, length: 0.22706587039644938, volume: 0.24642022646935474,
  height: 0.27082374597330877}
- {id: 2, label: BODY, length: 0.06881242318808106, volume: 0.16985201605655742, height: 0.6775067750677507}
- {id: 3, label: HEAD, length: 0.1177060581243459, volume: 0.1313282607393206, height: 0.9253658536585365}
- {id: 4, label: LEG_A, length: 0.2267138295049095, volume: 0.2373135222575041, height: 0.27082374597330877}
- {id: 5, label: ARM_A, length: 0.15031669146300114, volume: 0.10436762327002577,
  height: 0.8342225609756099}
- {id: 6, label: UNLABELED, length: 0.030290732165431163, volume: 0.0005991252770954408,
  height: 0.8170731707317074}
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
- [5, 6]
