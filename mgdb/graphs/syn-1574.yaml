id: syn-1574
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1968463644669996, volume: 0.09311138178373259, height: 0.8290598290598291}
- {id: 1, label: LEG_B, length: 0.2178888203016505, volume: 0.2514548653403708, height: 0.4687304565353346}
- {id: 2, label: BODY, length: 0.07979117031570754, volume: 0.18865881716064423, height: 0.6730769230769231}
- {id: 3, label: UNLABELED, length: 0.016600127130436893, volume: 0.008526187576126675,
  height: 0.7834757834757834}
- {id: 4, label: LEG_A, length: 0.268018650169585, volume: 0.2510488564081743, height: 0.26018099547511314}
- {id: 5, label: HEAD, length: 0.08279300013806364, volume: 0.11314115577209366, height: 0.9033119658119658}
- {id: 6, label: ARM_A, length: 0.1380618674775569, volume: 0.09405873595885776, height: 0.7097733184689705}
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
