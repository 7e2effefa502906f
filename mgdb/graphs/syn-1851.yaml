id: syn-1851
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.21555496568547544, volume: 0.10724194011288628,
  height: 0.7049919484702094}
- {id: 1, label: LEG_B, length: 0.2982185245186032, volume: 0.26346503396154214, height: 0.2615436467812605}
- {id: 2, label: BODY_ARM, length: 0.10164989280511554, volume: 0.22586817181670335,
  height: 0.6379653310599602}
- {id: 3, label: HEAD_UPARM, length: 0.10558956587655005, volume: 0.17679135176504354,
  height: 0.8834896277351522}
- {id: 4, label: LEG_A, length: 0.27898705111425576, volume: 0.22663350234382476,
  height: 0.2732919254658385}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
