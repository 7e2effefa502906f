id: syn-0252
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1665573307221369, volume: 0.09892919929678759, height: 0.7323348694316437}
- {id: 1, label: LEG_B, length: 0.2580411673857649, volume: 0.26578232379734695, height: 0.23378191856452712}
- {id: 2, label: BODY, length: 0.07410010665854044, volume: 0.18571200255713602, height: 0.5955026455026454}
- {id: 3, label: HEAD, length: 0.08125387336970821, volume: 0.11379255234137764, height: 0.784920634920635}
- {id: 4, label: LEG_A, length: 0.23381951609694246, volume: 0.24148953172446858,
  height: 0.3881330309901739}
- {id: 5, label: ARM_A, length: 0.1862280057669071, volume: 0.09429439028288317, height: 0.8504464285714286}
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
