id: syn-1250
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.1706453623292339, volume: 0.10534047701348082, height: 0.8258585858585857}
- {id: 1, label: LEG_B, length: 0.24672512796638335, volume: 0.23902523332181128,
  height: 0.24985507246376804}
- {id: 2, label: BODY, length: 0.07935221688091941, volume: 0.20186657449014864, height: 0.6541176470588236}
- {id: 3, label: HEAD_UPARM, length: 0.25973471441876833, volume: 0.22580366401659174,
  height: 0.8971014492753624}
- {id: 4, label: LEG_A, length: 0.24354257840469498, volume: 0.2279640511579675, height: 0.24985507246376804}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
