id: syn-0227
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.17862171292224552, volume: 0.1008416458852868, height: 0.7316468253968255}
- {id: 1, label: LEG_B, length: 0.23538701801543838, volume: 0.21633416458852867,
  height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.09358363861621209, volume: 0.2255299251870324, height: 0.6604938271604938}
- {id: 3, label: LEG_A, length: 0.24662412115255608, volume: 0.24703865336658357,
  height: 0.25966183574879215}
- {id: 4, label: HEAD, length: 0.07178472631505657, volume: 0.10551745635910224, height: 0.901851851851852}
- {id: 5, label: ARM_A, length: 0.17399878297849128, volume: 0.10473815461346633,
  height: 0.8312289562289561}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
