id: syn-3529
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03122158794657378, volume: 0.0025477707006369425,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.1698286441007237, volume: 0.10536851683348498, height: 0.8534730016211497}
- {id: 2, label: UNLABELED, length: 0.020846357854920977, volume: 0.0010312405216863815,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.239544599409007, volume: 0.2413709432817713, height: 0.2505446623093681}
- {id: 4, label: LOWBODY, length: 0.0712222268403526, volume: 0.17961783439490445,
  height: 0.6543209876543209}
- {id: 5, label: BODY, length: 0.012893841134518342, volume: 0.013163481953290871,
  height: 0.766803840877915}
- {id: 6, label: LEG_A, length: 0.21969458998230845, volume: 0.23985441310282077,
  height: 0.27858293075684387}
- {id: 7, label: HEAD, length: 0.08689681290009509, volume: 0.12205034880194116, height: 0.8946044810242342}
- {id: 8, label: ARM_A, length: 0.14785133983150003, volume: 0.09499545040946315,
  height: 0.73559670781893}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
