id: syn-1510
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: LEG_B, length: 0.2301947598326903, volume: 0.23588172615876396, height: 0.3893459915611814}
- {id: 1, label: HEAD_UPARM, length: 0.2612281674837447, volume: 0.21110815130527436,
  height: 0.8910291689598238}
- {id: 2, label: BODY, length: 0.08027761424388512, volume: 0.20071923281832713, height: 0.6711342764954084}
- {id: 3, label: LEG_A, length: 0.25321748347708056, volume: 0.2551944592434736, height: 0.25071729957805905}
- {id: 4, label: ARM_A, length: 0.17508197496259933, volume: 0.09709643047416089,
  height: 0.8190618019359641}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
