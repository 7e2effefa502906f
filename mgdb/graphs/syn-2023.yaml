id: syn-2023
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.21214700248443807, volume: 0.10563718428886969,
  height: 0.8297898338220919}
- {id: 1, label: LEG_B, length: 0.31541750745235325, volume: 0.2467108422164602, height: 0.2191328175370728}
- {id: 2, label: BODY_ARM, length: 0.11307147057111043, volume: 0.23720349563046192,
  height: 0.5681818181818182}
- {id: 3, label: HEAD_UPARM, length: 0.10289569617815339, volume: 0.18236819360414866,
  height: 0.7611408199643493}
- {id: 4, label: LEG_A, length: 0.2564683233139449, volume: 0.22808028426005952, height: 0.250097125097125}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
