id: syn-2450
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.26489458830022583, volume: 0.24478928951772402,
  height: 0.9002531645569618}
- {id: 1, label: LEG_B, length: 0.23276258867900756, volume: 0.2457021147116994, height: 0.39853325296363273}
- {id: 2, label: BODY, length: 0.07115009806625185, volume: 0.16795983569146508, height: 0.6585091420534459}
- {id: 3, label: ARM_A, length: 0.16845374276567615, volume: 0.10139966529742887,
  height: 0.8587816455696202}
- {id: 4, label: LEG_A, length: 0.22255946345000396, volume: 0.2384755819260612, height: 0.2667205314660202}
- {id: 5, label: UNLABELED, length: 0.020932155126800106, volume: 0.0007606876616461282,
  height: 0.9063291139240506}
- {id: 6, label: UNLABELED, length: 0.01924736361203462, volume: 0.0009128251939753538,
  height: 0.8886075949367086}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
