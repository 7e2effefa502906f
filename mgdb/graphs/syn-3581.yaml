id: syn-3581
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25831411062634296, volume: 0.20588413709432823,
  height: 0.45459888333823095}
- {id: 1, label: ARM_B, length: 0.08579229151228877, volume: 0.17179253867151958,
  height: 0.668925702811245}
- {id: 2, label: LEG_A, length: 0.32739504474225123, volume: 0.29360024264482865,
  height: 0.2833556448014279}
- {id: 3, label: HEAD_UPARM, length: 0.12443959311948379, volume: 0.18780709736123755,
  height: 0.885140562248996}
- {id: 4, label: ARM_A, length: 0.20405895999963322, volume: 0.14091598422808616,
  height: 0.7085676037483267}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
