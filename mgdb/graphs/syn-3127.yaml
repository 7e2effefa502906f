id: syn-3127
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.026918681797219998, volume: 0.0025049339608319418,
  height: 0.9197530864197532}
- {id: 1, label: ARM_B, length: 0.15407940673523762, volume: 0.09602246849855778,
  height: 0.870967741935484}
- {id: 2, label: UNLABELED, length: 0.018998054257457896, volume: 0.0010626992561105207,
  height: 0.9135802469135803}
- {id: 3, label: LEG_B, length: 0.23797701577728653, volume: 0.24540762107180814,
  height: 0.26699588477366254}
- {id: 4, label: BODY, length: 0.08367191307001685, volume: 0.20623956277516323, height: 0.6730681298582534}
- {id: 5, label: HEAD, length: 0.07596377115998812, volume: 0.11461970548049188, height: 0.9005083514887436}
- {id: 6, label: ARM_A, length: 0.1682831979779907, volume: 0.10209503567633217, height: 0.7430555555555556}
- {id: 7, label: LEG_A, length: 0.23410795922480235, volume: 0.23204797328070445,
  height: 0.27195517030032396}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
