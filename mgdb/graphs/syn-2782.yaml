id: syn-2782
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1841313457260499, volume: 0.09412018091751023, height: 0.8408521303258144}
- {id: 1, label: BODY, length: 0.014240440505825337, volume: 0.013784191255653673,
  height: 0.7843915343915345}
- {id: 2, label: LEG_B, length: 0.24423146231707535, volume: 0.2622227008399742, height: 0.27050264550264547}
- {id: 3, label: HEAD, length: 0.07833153953549729, volume: 0.11242730992892527, height: 0.8988095238095238}
- {id: 4, label: LOWBODY, length: 0.0666910156284361, volume: 0.16950247684686626,
  height: 0.6731150793650794}
- {id: 5, label: LEG_A, length: 0.24423146231707543, volume: 0.25123842343312514,
  height: 0.27050264550264547}
- {id: 6, label: ARM_A, length: 0.16814273397004068, volume: 0.0967047167779453, height: 0.8396825396825395}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
