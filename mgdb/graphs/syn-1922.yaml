id: syn-1922
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2748389964112285, volume: 0.23855279929404843, height: 0.3881313131313131}
- {id: 1, label: BODY_ARM, length: 0.10239480021308198, volume: 0.21619766643788607,
  height: 0.5888888888888889}
- {id: 2, label: HEAD_UPARM, length: 0.09911621558764361, volume: 0.18011569761741347,
  height: 0.7666666666666666}
- {id: 3, label: LEG_A, length: 0.3147181850273839, volume: 0.26492793411118737, height: 0.22570806100217863}
- {id: 4, label: ARM_A, length: 0.20893180276066198, volume: 0.10020590253946465,
  height: 0.8336917562724013}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
