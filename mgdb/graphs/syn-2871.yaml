id: syn-2871
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.019161568206507065, volume: 0.0007458710708577517,
  height: 0.6320987654320986}
- {id: 1, label: UNLABELED, length: 0.03139802187075945, volume: 0.0009589770911028237,
  height: 0.6438271604938272}
- {id: 2, label: ARM_A, length: 0.1828411057963849, volume: 0.08907831646244008, height: 0.7657978966620942}
- {id: 3, label: LEG_B, length: 0.2890602945214523, volume: 0.25007991475759195, height: 0.29638028050726467}
- {id: 4, label: BODY_ARM, length: 0.09031834137932084, volume: 0.22972828982418755,
  height: 0.7032195594287097}
- {id: 5, label: HEAD_UPARM, length: 0.09091460696300639, volume: 0.17059136920618007,
  height: 0.9012345679012346}
- {id: 6, label: LEG_A, length: 0.29630606126256903, volume: 0.2588172615876399, height: 0.2816555872111427}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
