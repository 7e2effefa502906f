id: syn-2427
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LOWARM_A, length: 0.06593252021659268, volume: 0.013922702373706632,
  height: 0.6259469696969697}
- {id: 1, label: LOWARM_B, length: 0.025368125830909454, volume: 0.010575167376749845,
  height: 0.7434895833333333}
- {id: 2, label: UNLABELED, length: 0.03446491343680436, volume: 0.002891052951917224,
  height: 0.7178819444444442}
- {id: 3, label: ARM_B, length: 0.05568957012925651, volume: 0.06824406573341447,
  height: 0.8049768518518519}
- {id: 4, label: UNLABELED, length: 0.03091575648142401, volume: 0.004793061472915398,
  height: 0.7802083333333334}
- {id: 5, label: BODY, length: 0.02109263688974298, volume: 0.02449786975045648, height: 0.75}
- {id: 6, label: HEAD, length: 0.07744315347195815, volume: 0.12477175897748019, height: 0.8906249999999999}
- {id: 7, label: LEG_B, length: 0.2195823702389307, volume: 0.24010955569080944, height: 0.29560810810810795}
- {id: 8, label: LOWBODY, length: 0.06967373335432536, volume: 0.15543213633597078,
  height: 0.625}
- {id: 9, label: ARM_A, length: 0.16577596787967486, volume: 0.11594643944004866,
  height: 0.8374999999999999}
- {id: 10, label: LEG_A, length: 0.23406125207038092, volume: 0.2388161898965307,
  height: 0.2827380952380952}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 8]
- [5, 9]
- [7, 8]
- [7, 10]
- [8, 9]
- [8, 10]
