id: syn-0696
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1731309917128145, volume: 0.1051298987230295, height: 0.8441722972972974}
- {id: 1, label: BODY, length: 0.08186356157756108, volume: 0.18538088947600176, height: 0.675975975975976}
- {id: 2, label: LEG_B, length: 0.266322635331668, volume: 0.24977983267283133, height: 0.2723787617404637}
- {id: 3, label: HEAD, length: 0.08357573962591468, volume: 0.12604579480405106, height: 0.897804054054054}
- {id: 4, label: ARM_A, length: 0.13605387468818403, volume: 0.10744165565830031,
  height: 0.711916461916462}
- {id: 5, label: LEG_A, length: 0.2590531970638578, volume: 0.226221928665786, height: 0.26596161378770067}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
