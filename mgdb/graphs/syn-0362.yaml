id: syn-0362
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.17590381014054493, volume: 0.0986024844720497, height: 0.8227450980392156}
- {id: 1, label: LEG_B, length: 0.24827425127282926, volume: 0.24782608695652172,
  height: 0.25617021276595736}
- {id: 2, label: BODY, length: 0.08258397430956249, volume: 0.2093167701863354, height: 0.6674509803921569}
- {id: 3, label: HEAD_UPARM, length: 0.2445424367608772, volume: 0.20838509316770187,
  height: 0.8964341085271319}
- {id: 4, label: LEG_A, length: 0.2486955275161861, volume: 0.23586956521739127, height: 0.25617021276595736}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
