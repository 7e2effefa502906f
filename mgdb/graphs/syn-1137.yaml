id: syn-1137
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03672697631769528, volume: 0.0034515488825610494,
  height: 0.9667318982387476}
- {id: 1, label: ARM_B, length: 0.1455057354390277, volume: 0.092070066442316, height: 0.8893572181243415}
- {id: 2, label: UNLABELED, length: 0.018854408370922292, volume: 0.0006903097765122098,
  height: 0.958904109589041}
- {id: 3, label: LEG_B, length: 0.23524245872275285, volume: 0.23876089395116057,
  height: 0.2567004169148302}
- {id: 4, label: BODY, length: 0.0726800990854779, volume: 0.19760117352662007, height: 0.6652397260273972}
- {id: 5, label: HEAD, length: 0.0836395070169534, volume: 0.12589524549141426, height: 0.9024979854955679}
- {id: 6, label: ARM_A, length: 0.17514278897450686, volume: 0.10932781085512122,
  height: 0.6772260273972603}
- {id: 7, label: LEG_A, length: 0.23220802607266375, volume: 0.23220295107429456,
  height: 0.2567004169148302}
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
