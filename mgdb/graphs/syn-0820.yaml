id: syn-0820
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16265692650296007, volume: 0.09575999114358463,
  height: 0.8099537037037037}
- {id: 1, label: LEG_B, length: 0.24892318549303005, volume: 0.24200154987268904,
  height: 0.26666666666666655}
- {id: 2, label: BODY, length: 0.0802834736815602, volume: 0.19639101073840365, height: 0.674045138888889}
- {id: 3, label: HEAD, length: 0.07191377997766832, volume: 0.11070519207350826, height: 0.908234126984127}
- {id: 4, label: ARM_A, length: 0.2029884607321918, volume: 0.16074393889073396, height: 0.7311197916666666}
- {id: 5, label: LEG_A, length: 0.2332341736125895, volume: 0.1943983172810805, height: 0.2711805555555556}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
