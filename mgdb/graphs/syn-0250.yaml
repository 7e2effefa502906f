id: syn-0250
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18192966434028704, volume: 0.09929742388758782,
  height: 0.726643598615917}
- {id: 1, label: LEG_B, length: 0.24719372808829182, volume: 0.24918032786885244,
  height: 0.22603254067584475}
- {id: 2, label: BODY, length: 0.08222455766262769, volume: 0.21046057767369244, height: 0.5889273356401384}
- {id: 3, label: HEAD, length: 0.07429560037324247, volume: 0.10710382513661201, height: 0.787450980392157}
- {id: 4, label: LEG_A, length: 0.2476131708803515, volume: 0.2371584699453552, height: 0.22603254067584475}
- {id: 5, label: ARM_A, length: 0.1667432786551996, volume: 0.09679937548790007, height: 0.832549019607843}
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
