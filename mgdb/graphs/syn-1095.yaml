id: syn-1095
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.019659419368410726, volume: 0.0034897923573547376,
  height: 0.43820224719101125}
- {id: 1, label: ARM_B, length: 0.15162509008183053, volume: 0.11184784505321933,
  height: 0.5877268798617112}
- {id: 2, label: UNLABELED, length: 0.02031083157280797, volume: 0.000610713662537079,
  height: 0.44382022471910115}
- {id: 3, label: LEG_B, length: 0.21936014765522868, volume: 0.23259466061769324,
  height: 0.34124011652101544}
- {id: 4, label: LOWBODY, length: 0.07036989522278747, volume: 0.17728145175362067,
  height: 0.5612983770287141}
- {id: 5, label: BODY, length: 0.020310831572807976, volume: 0.027220380387366953,
  height: 0.6573033707865168}
- {id: 6, label: LEG_A, length: 0.24018893045180234, volume: 0.25013086721340083,
  height: 0.22605076987099446}
- {id: 7, label: HEAD, length: 0.08178526947596503, volume: 0.12100854999127551, height: 0.7528089887640449}
- {id: 8, label: ARM_A, length: 0.1763895845983592, volume: 0.07581573896353168, height: 0.8370786516853931}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
