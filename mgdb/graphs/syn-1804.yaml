id: syn-1804
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16675061590845391, volume: 0.10752688172043012,
  height: 0.6000749625187408}
- {id: 1, label: LEG_B, length: 0.2095574727594923, volume: 0.23655913978494628, height: 0.23922333704942392}
- {id: 2, label: BODY, length: 0.0789993055663111, volume: 0.1958321438766772, height: 0.5436913895993181}
- {id: 3, label: HEAD, length: 0.07393089069727636, volume: 0.11732800456751358, height: 0.733016304347826}
- {id: 4, label: LEG_A, length: 0.2582029937719777, volume: 0.23960414882481687, height: 0.20960530373111314}
- {id: 5, label: ARM_A, length: 0.18641270652711456, volume: 0.10172233323817681,
  height: 0.8046772068511199}
- {id: 6, label: UNLABELED, length: 0.02614601476937401, volume: 0.001427347987439338,
  height: 0.9869565217391305}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
