id: syn-3559
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.24782004156738374, volume: 0.22634670666166726,
  height: 0.45440297776471733}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11836880611961917, volume: 0.21503562054743153,
  height: 0.8853413654618474}
- {id: 2, label: BODY_ARM, length: 0.09417356666321515, volume: 0.17385326834145728,
  height: 0.6746987951807228}
- {id: 3, label: LEG_A, length: 0.3049031300217868, volume: 0.2830271216097987, height: 0.2725517454433117}
- {id: 4, label: ARM_A, length: 0.23473445562799516, volume: 0.10173728283964503,
  height: 0.8390318028872245}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
