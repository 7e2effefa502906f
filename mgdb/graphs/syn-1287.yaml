id: syn-1287
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.2001310442944371, volume: 0.1238450604122246, height: 0.9059652029826013}
- {id: 1, label: BODY, length: 0.06938668234749244, volume: 0.1442786069651741, height: 0.6971830985915494}
- {id: 2, label: HEAD_UPARM, length: 0.2561807746927856, volume: 0.2347192608386638,
  height: 0.9519289650949173}
- {id: 3, label: LEG_B, length: 0.2618405321203329, volume: 0.27469793887704336, height: 0.2966736589751273}
- {id: 4, label: LEG_A, length: 0.212460966544952, volume: 0.22245913290689412, height: 0.4703484062268348}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
