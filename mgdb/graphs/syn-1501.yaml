id: syn-1501
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1893463053538204, volume: 0.09440892395592437, height: 0.8290598290598291}
- {id: 1, label: LEG_B, length: 0.2578068500931687, volume: 0.2633655284995239, height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.07351991925643193, volume: 0.18310433954564007, height: 0.6730769230769231}
- {id: 3, label: UNLABELED, length: 0.01596764435585439, volume: 0.00857026254931302,
  height: 0.7834757834757834}
- {id: 4, label: LEG_A, length: 0.21281814217424252, volume: 0.2458168956604544, height: 0.4687304565353346}
- {id: 5, label: HEAD, length: 0.0796384974025202, volume: 0.10910080261188955, height: 0.9033119658119658}
- {id: 6, label: ARM_A, length: 0.17090264136396185, volume: 0.0956332471772548, height: 0.8307433307433307}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
