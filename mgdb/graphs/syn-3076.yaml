id: syn-3076
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1908161481765228, volume: 0.10246088409539725, height: 0.5951696377228293}
- {id: 1, label: BODY, length: 0.08091605117055017, volume: 0.19216162843688292, height: 0.5797872340425532}
- {id: 2, label: UNLABELED, length: 0.010874644655223559, volume: 0.0048610056205377495,
  height: 0.6808510638297873}
- {id: 3, label: HEAD, length: 0.07848510195180916, volume: 0.11491721099802522, height: 0.7712765957446809}
- {id: 4, label: LEG_B, length: 0.23740533382898837, volume: 0.23986024608840958,
  height: 0.23958333333333331}
- {id: 5, label: ARM_A, length: 0.1524527072057102, volume: 0.09835941060306852, height: 0.8407687028140015}
- {id: 6, label: LEG_A, length: 0.24905001301119573, volume: 0.2473796141576789, height: 0.23529411764705882}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
