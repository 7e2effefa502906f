id: syn-1940
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2672434882191051, volume: 0.23762086141224728, height: 0.37161508704061896}
- {id: 1, label: BODY_ARM, length: 0.09956499602224726, volume: 0.2153530618224436,
  height: 0.5638297872340426}
- {id: 2, label: HEAD_UPARM, length: 0.09637701904967569, volume: 0.1804863756226194,
  height: 0.7340425531914894}
- {id: 3, label: LEG_A, length: 0.3060205672082263, volume: 0.26389295829670867, height: 0.21610346266166042}
- {id: 4, label: ARM_A, length: 0.23079392950074568, volume: 0.10264674284598105,
  height: 0.8241725768321513}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
