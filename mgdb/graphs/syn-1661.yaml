id: syn-1661
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.15574490165731955, volume: 0.09918785780854747,
  height: 0.8494318181818181}
- {id: 1, label: LEG_B, length: 0.24261545530093945, volume: 0.23831713486885903,
  height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08536908849037357, volume: 0.2025029956064439, height: 0.6825396825396826}
- {id: 3, label: HEAD, length: 0.07172529093360439, volume: 0.11356676873918253, height: 0.908225108225108}
- {id: 4, label: ARM_A, length: 0.20544720902117106, volume: 0.15736919185195047,
  height: 0.731962481962482}
- {id: 5, label: UNLABELED, length: 0.012009157189083934, volume: 0.005458660631074424,
  height: 0.5584415584415584}
- {id: 6, label: LEG_A, length: 0.22708889740750804, volume: 0.18359739049394222,
  height: 0.2503453992815694}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
