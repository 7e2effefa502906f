id: syn-2382
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2579310624255896, volume: 0.20679343658948013, height: 0.4626630679262258}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.1319695208920418, volume: 0.20901702192915197,
  height: 0.8779914529914531}
- {id: 2, label: BODY_ARM, length: 0.08921313952067013, volume: 0.16991259009354392,
  height: 0.6666666666666666}
- {id: 3, label: LEG_A, length: 0.31775269012824364, volume: 0.2881459898788529, height: 0.2824001395429967}
- {id: 4, label: ARM_A, length: 0.20313358703345474, volume: 0.126130961508971, height: 0.7120924343146565}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
