id: syn-3595
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2605967323277155, volume: 0.22487745098039214, height: 0.45469683612498774}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.11994357584439004, volume: 0.2242647058823529,
  height: 0.8855421686746987}
- {id: 2, label: BODY_ARM, length: 0.09844654213310287, volume: 0.16734068627450976,
  height: 0.6802208835341366}
- {id: 3, label: LEG_A, length: 0.32436556414504086, volume: 0.27696078431372545,
  height: 0.2725517454433117}
- {id: 4, label: ARM_A, length: 0.19664758554975073, volume: 0.10655637254901959,
  height: 0.6785714285714285}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
