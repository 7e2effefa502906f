id: syn-3195
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020576557725995617, volume: 0.0005799202609641174,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.01673508407018404, volume: 0.0018847408481333819,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.015304772316414033, volume: 0.0010148604566872054,
  height: 0.9386574074074073}
- {id: 3, label: ARM_B, length: 0.15832396582360597, volume: 0.09467198260239218,
  height: 0.7640291806958474}
- {id: 4, label: LEG_B, length: 0.20590561643091188, volume: 0.26197897789054003,
  height: 0.2237103174603175}
- {id: 5, label: LOWBODY, length: 0.05104241589262094, volume: 0.06248640811888365,
  height: 0.47411616161616155}
- {id: 6, label: BODY, length: 0.054324194787645635, volume: 0.1022834360275462, height: 0.535218253968254}
- {id: 7, label: HEAD, length: 0.08333233686412929, volume: 0.12127582457412106, height: 0.7770467836257309}
- {id: 8, label: LEG_A, length: 0.2197596146685325, volume: 0.2534976440739398, height: 0.22017045454545445}
- {id: 9, label: ARM_A, length: 0.17469544141996005, volume: 0.10032620514679232,
  height: 0.6891891891891895}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 6]
- [3, 7]
- [3, 9]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
