id: syn-3534
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17105156207350786, volume: 0.13653588943379402,
  height: 0.5742187500000001}
- {id: 1, label: LEG_B, length: 0.14034547973700834, volume: 0.08755015604101651,
  height: 0.1674107142857143}
- {id: 2, label: LEG_A, length: 0.09378345824625824, volume: 0.16445608559964334,
  height: 0.4135416666666666}
- {id: 3, label: BODY, length: 0.05994062845509121, volume: 0.11781096745430229, height: 0.5949519230769232}
- {id: 4, label: HEAD, length: 0.09297154382783285, volume: 0.13129736959429336, height: 0.8585526315789472}
- {id: 5, label: LEG_A, length: 0.23184543102222183, volume: 0.25991975033437364,
  height: 0.2496279761904761}
- {id: 6, label: ARM_A, length: 0.18341794734661673, volume: 0.10053499777084263,
  height: 0.6772629310344829}
- {id: 7, label: UNLABELED, length: 0.026643949291462844, volume: 0.0018947837717342847,
  height: 0.5406249999999999}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
