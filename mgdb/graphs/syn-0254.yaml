id: syn-0254
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17730948945797628, volume: 0.09692671394799053,
  height: 0.5922619047619048}
- {id: 1, label: LEG_B, length: 0.23306654750338018, volume: 0.24680851063829787,
  height: 0.3504273504273505}
- {id: 2, label: HEAD, length: 0.07834518526912175, volume: 0.11205673758865248, height: 0.784920634920635}
- {id: 3, label: BODY, length: 0.08054377646034294, volume: 0.20504334121355397, height: 0.5900297619047619}
- {id: 4, label: LEG_A, length: 0.24931672711872185, volume: 0.24255319148936166,
  height: 0.23369565217391297}
- {id: 5, label: ARM_A, length: 0.181418274190457, volume: 0.09661150512214342, height: 0.8504464285714286}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
