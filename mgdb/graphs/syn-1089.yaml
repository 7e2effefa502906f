id: syn-1089
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2544002273251481, volume: 0.21721794290892615, height: 0.44740686632578536}
- {id: 1, label: BODY_ARM, length: 0.0993568967831538, volume: 0.20407793384685094,
  height: 0.6824324324324325}
- {id: 2, label: LEG_A, length: 0.31740339233156706, volume: 0.2938830992297236, height: 0.29054054054054057}
- {id: 3, label: HEAD_UPARM, length: 0.10724943931739574, volume: 0.17933846850928864,
  height: 0.891891891891892}
- {id: 4, label: ARM_A, length: 0.22159004424273546, volume: 0.10548255550521068,
  height: 0.7360038610038611}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
