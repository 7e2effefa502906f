id: syn-2443
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23812740586276657, volume: 0.2337418239230133, height: 0.3949156256848564}
- {id: 1, label: ARM_B, length: 0.12874861997905765, volume: 0.11600631531463798,
  height: 0.7002442002442003}
- {id: 2, label: HEAD, length: 0.09451445531120754, volume: 0.14525223667393428, height: 0.8903133903133903}
- {id: 3, label: BODY, length: 0.06951686641147486, volume: 0.1416434854522216, height: 0.6733821733821734}
- {id: 4, label: LEG_A, length: 0.2455662263871382, volume: 0.2592286294263589, height: 0.27653133903133903}
- {id: 5, label: ARM_A, length: 0.18047871563406698, volume: 0.10247349823321554,
  height: 0.8697916666666665}
- {id: 6, label: UNLABELED, length: 0.022426384897799335, volume: 0.0007518231711901361,
  height: 0.9179487179487179}
- {id: 7, label: UNLABELED, length: 0.02062132551648885, volume: 0.0009021878054281632,
  height: 0.8999999999999998}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
