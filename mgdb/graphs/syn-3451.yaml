id: syn-3451
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.015754838882564175, volume: 0.0006019382411364594,
  height: 0.8965863453815262}
- {id: 1, label: ARM_B, length: 0.15919988256721884, volume: 0.09847709624992476,
  height: 0.8754692238341122}
- {id: 2, label: UNLABELED, length: 0.015807048689080196, volume: 0.0007223258893637513,
  height: 0.923694779116466}
- {id: 3, label: LEG_B, length: 0.20802015094934706, volume: 0.24757719857942573,
  height: 0.26756080927483517}
- {id: 4, label: BODY, length: 0.0638898461448588, volume: 0.03467164268946006, height: 0.7828098106712565}
- {id: 5, label: LOWBODY, length: 0.06316908980845462, volume: 0.16125925480045747,
  height: 0.6637643009010835}
- {id: 6, label: HEAD, length: 0.07602224702768515, volume: 0.12339733943297417, height: 0.8966341556703002}
- {id: 7, label: LEG_A, length: 0.20769763837063762, volume: 0.2384277373141516, height: 0.26756080927483517}
- {id: 8, label: ARM_A, length: 0.15887736998850943, volume: 0.0935412026726058, height: 0.8747807556757645}
- {id: 9, label: UNLABELED, length: 0.015807048689080207, volume: 0.0007223258893637513,
  height: 0.923694779116466}
- {id: 10, label: UNLABELED, length: 0.01575483888256417, volume: 0.0006019382411364594,
  height: 0.8965863453815262}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
