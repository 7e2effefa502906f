id: syn-1114
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_r+arms_forward+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_r
  left_arm_pose: arms_forward
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17480205239636065, volume: 0.1130894667254297, height: 0.8815270935960593}
- {id: 1, label: LEG_B, length: 0.23317343385768047, volume: 0.2393124724548259, height: 0.265986394557823}
- {id: 2, label: BODY, length: 0.07625238070010346, volume: 0.19594535037461439, height: 0.6585714285714286}
- {id: 3, label: HEAD, length: 0.11785719970682974, volume: 0.1404142794182459, height: 0.9262987012987015}
- {id: 4, label: LEG_A, length: 0.2288126099928612, volume: 0.21868664609960334, height: 0.2785714285714286}
- {id: 5, label: ARM_A, length: 0.16910232334616435, volume: 0.09255178492728074,
  height: 0.8532258064516132}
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
