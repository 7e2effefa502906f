id: syn-2264
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.22822254967268799, volume: 0.11714966561611193,
  height: 0.7017463235294117}
- {id: 1, label: BODY_ARM, length: 0.10649614666050736, volume: 0.20870166807594742,
  height: 0.6323529411764706}
- {id: 2, label: LEG_B, length: 0.2727570218779741, volume: 0.24375432392958724, height: 0.2790143084260731}
- {id: 3, label: HEAD_UPARM, length: 0.11404566811828719, volume: 0.19878545622261515,
  height: 0.8750000000000002}
- {id: 4, label: LEG_A, length: 0.2784786136705434, volume: 0.23160888615573835, height: 0.26040172166427544}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
