id: syn-2663
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1641044284599567, volume: 0.10353014037985137, height: 0.5594936708860758}
- {id: 1, label: LEG_B, length: 0.22906434032833267, volume: 0.25681255161023947,
  height: 0.1990919097413318}
- {id: 2, label: LOWBODY, length: 0.04038302100380983, volume: 0.04975227085053674,
  height: 0.40576652601969054}
- {id: 3, label: BODY, length: 0.06534144033860602, volume: 0.13790255986787778, height: 0.49409282700421936}
- {id: 4, label: HEAD, length: 0.07852866892460955, volume: 0.11034269199009082, height: 0.7081161578555472}
- {id: 5, label: LEG_A, length: 0.24110794858666576, volume: 0.24370355078447561,
  height: 0.19881673087506874}
- {id: 6, label: ARM_A, length: 0.18147015235801964, volume: 0.09795623451692816,
  height: 0.7922561429635144}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
