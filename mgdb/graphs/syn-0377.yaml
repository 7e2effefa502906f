id: syn-0377
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.17652298700070465, volume: 0.10206297502714441,
  height: 0.7316468253968255}
- {id: 1, label: LEG_B, length: 0.24195975537285533, volume: 0.25050411043896387,
  height: 0.2534979423868312}
- {id: 2, label: BODY, length: 0.08644418694370615, volume: 0.2059872809058477, height: 0.6669389978213508}
- {id: 3, label: HEAD, length: 0.07353564785204059, volume: 0.10345897316581355, height: 0.901851851851852}
- {id: 4, label: ARM_A, length: 0.19049506007257255, volume: 0.13851403753683886,
  height: 0.717013888888889}
- {id: 5, label: LOWBODY, length: 0.012841122589600377, volume: 0.01582131223825035,
  height: 0.5339506172839505}
- {id: 6, label: LEG_A, length: 0.21820124016852027, volume: 0.18365131068714133,
  height: 0.2638888888888889}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
