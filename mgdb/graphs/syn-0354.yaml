id: syn-0354
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.21109775459803373, volume: 0.09290724863600935,
  height: 0.8604797979797981}
- {id: 1, label: BODY, length: 0.08670637951262439, volume: 0.18737334372564304, height: 0.6402777777777777}
- {id: 2, label: LEG_B, length: 0.2618147680376644, volume: 0.25066250974279036, height: 0.25966183574879215}
- {id: 3, label: HEAD_UPARM, length: 0.09498988317016059, volume: 0.17116134060795013,
  height: 0.8876633986928104}
- {id: 4, label: LEG_A, length: 0.2401613271315584, volume: 0.21356196414653156, height: 0.27083333333333337}
- {id: 5, label: ARM_A, length: 0.10522988754995845, volume: 0.08433359314107562,
  height: 0.6997549019607843}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
