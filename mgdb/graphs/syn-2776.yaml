id: syn-2776
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1808944799603956, volume: 0.09049437725440271, height: 0.590133101851852}
- {id: 1, label: BODY, length: 0.08110852198097873, volume: 0.1946743051135158, height: 0.5888310185185185}
- {id: 2, label: HEAD, length: 0.0771631341936558, volume: 0.11266709102482494, height: 0.7705269607843137}
- {id: 3, label: LEG_B, length: 0.2359244522971916, volume: 0.25153829832378527, height: 0.3523148148148148}
- {id: 4, label: ARM_A, length: 0.17049572201464622, volume: 0.10513473371525567,
  height: 0.8298100490196079}
- {id: 5, label: LEG_A, length: 0.2544136895531322, volume: 0.24549119456821558, height: 0.2311320754716981}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
