id: syn-1607
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l+kick_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
  left_arm_pose: kick_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1947608716304101, volume: 0.09093358480398761, height: 0.9099099099099099}
- {id: 1, label: LEG_B, length: 0.21565386519732294, volume: 0.22874848444025325,
  height: 0.27634611355541583}
- {id: 2, label: BODY, length: 0.08770517471787923, volume: 0.23305940994207192, height: 0.6826826826826827}
- {id: 3, label: HEAD, length: 0.06767020896043213, volume: 0.11006331671830795, height: 0.9111969111969112}
- {id: 4, label: LEG_A, length: 0.23130821764153986, volume: 0.24397144011855043,
  height: 0.2608778991757714}
- {id: 5, label: ARM_A, length: 0.16577576769335226, volume: 0.0885086892092146, height: 0.816722972972973}
- {id: 6, label: UNLABELED, length: 0.03712589415906362, volume: 0.0047150747676141715,
  height: 0.7432432432432432}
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
