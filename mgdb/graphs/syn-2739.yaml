id: syn-2739
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.25778313237017597, volume: 0.2453776245691006, height: 0.30388357874795485}
- {id: 1, label: ARM_A, length: 0.18764006780544978, volume: 0.10216233155750548,
  height: 0.8141048824593125}
- {id: 2, label: BODY, length: 0.07883495191583952, volume: 0.19074480309202968, height: 0.7210225862496897}
- {id: 3, label: HEAD_UPARM, length: 0.21121166213646078, volume: 0.21153243497336258,
  height: 0.9587871651457169}
- {id: 4, label: LEG_A, length: 0.264530185772074, volume: 0.2501828058080017, height: 0.2887861084063615}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
