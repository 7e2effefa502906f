id: syn-2902
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.1718559304214654, volume: 0.08337747642758767, height: 0.6285714285714286}
- {id: 1, label: BODY, length: 0.08076456720803457, volume: 0.20987392732280957, height: 0.617123617123617}
- {id: 2, label: UNLABELED, length: 0.015022906073114304, volume: 0.009852738637567537,
  height: 0.7503607503607502}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.26255743936464826, volume: 0.2157008157643818,
  height: 0.8764502164502164}
- {id: 4, label: LEG_B, length: 0.24354047112931762, volume: 0.23710138785888332,
  height: 0.249062049062049}
- {id: 5, label: LEG_A, length: 0.22625868580341993, volume: 0.24409365398876998,
  height: 0.27189831445150603}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
