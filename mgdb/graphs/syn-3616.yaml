id: syn-3616
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.24923976446494342, volume: 0.22552392868314045,
  height: 0.45469683612498774}
- {id: 1, label: HEAD_UPARM, length: 0.11904692280195832, volume: 0.21714106975289332,
  height: 0.8853413654618474}
- {id: 2, label: BODY_ARM, length: 0.09471307254050827, volume: 0.17297466374726306,
  height: 0.6746987951807228}
- {id: 3, label: LEG_A, length: 0.3066498731523736, volume: 0.2836409133562715, height: 0.2725517454433117}
- {id: 4, label: ARM_A, length: 0.2303503670402164, volume: 0.10071942446043165, height: 0.8174411933448077}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
