id: syn-1625
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1952698202977521, volume: 0.15327481431465226, height: 0.5724400871459695}
- {id: 1, label: LEG_B, length: 0.22346840754434838, volume: 0.18068872383524645,
  height: 0.20586419753086427}
- {id: 2, label: HEAD, length: 0.08322336483084881, volume: 0.11073598919648886, height: 0.7712191358024693}
- {id: 3, label: BODY, length: 0.09486657243038658, volume: 0.21255908170155302, height: 0.5616140832190214}
- {id: 4, label: LOWBODY, length: 0.014915145345087293, volume: 0.01147873058744092,
  height: 0.4334705075445816}
- {id: 5, label: ARM_A, length: 0.15477019842126055, volume: 0.07859554355165428,
  height: 0.8392775491540924}
- {id: 6, label: LEG_A, length: 0.23348649113031622, volume: 0.2526671168129642, height: 0.25037411148522265}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
