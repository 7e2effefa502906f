id: syn-0385
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18003269216134363, volume: 0.1047960137028963, height: 0.7899305555555556}
- {id: 1, label: BODY, length: 0.08633344256340339, volume: 0.20367486764247897, height: 0.6535947712418301}
- {id: 2, label: HEAD, length: 0.07827348812161604, volume: 0.11040174400498287, height: 0.8949652777777777}
- {id: 3, label: LEG_B, length: 0.24013083348906575, volume: 0.2510121457489879, height: 0.25966183574879215}
- {id: 4, label: ARM_A, length: 0.1892250221989333, volume: 0.13407038305823732, height: 0.716579861111111}
- {id: 5, label: LOWBODY, length: 0.010503959327439014, volume: 0.012145748987854251,
  height: 0.5324074074074074}
- {id: 6, label: LEG_A, length: 0.21550056213819888, volume: 0.18389909685456246,
  height: 0.2638888888888889}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
