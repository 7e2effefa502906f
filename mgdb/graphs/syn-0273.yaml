id: syn-0273
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.23520770711840733, volume: 0.240889730241363, height: 0.44694498804087845}
- {id: 1, label: ARM_B, length: 0.16723186118642513, volume: 0.09875374664773624,
  height: 0.8426866990720284}
- {id: 2, label: BODY, length: 0.07440020020069486, volume: 0.1938791607509071, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.08120108345752758, volume: 0.11074301940369144, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2587699068817082, volume: 0.2626597255087553, height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.18318924115523677, volume: 0.09307461744754694,
  height: 0.6815068493150684}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
