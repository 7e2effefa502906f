id: syn-1460
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02096154144840627, volume: 0.003570956222721862,
  height: 0.5563380281690141}
- {id: 1, label: UNLABELED, length: 0.019354707442037322, volume: 0.0007935458272715249,
  height: 0.5563380281690141}
- {id: 2, label: ARM_A, length: 0.17975231211525033, volume: 0.09800290966803332,
  height: 0.7271778821074596}
- {id: 3, label: LEG_B, length: 0.29010277678060664, volume: 0.23330247321782832,
  height: 0.2535211267605633}
- {id: 4, label: BODY_ARM, length: 0.10517067757632848, volume: 0.2547282105541595,
  height: 0.6338028169014086}
- {id: 5, label: HEAD_UPARM, length: 0.10430328668776688, volume: 0.17206718688004233,
  height: 0.8802816901408451}
- {id: 6, label: LEG_A, length: 0.2803546979496042, volume: 0.2375347176299431, height: 0.28553137003841234}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
