id: syn-3567
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03080805300634953, volume: 0.0025474616364408323,
  height: 0.7734335839598999}
- {id: 1, label: ARM_B, length: 0.16757923646948036, volume: 0.1068720810335416, height: 0.7276980329611907}
- {id: 2, label: UNLABELED, length: 0.02057024450142404, volume: 0.0010311154242736702,
  height: 0.7719298245614035}
- {id: 3, label: LEG_B, length: 0.23637179276742437, volume: 0.24134166312852554,
  height: 0.21362229102167177}
- {id: 4, label: LOWBODY, length: 0.07027887702196853, volume: 0.17735185297507128,
  height: 0.5578947368421052}
- {id: 5, label: BODY, length: 0.017429274161350865, volume: 0.025292654818948265,
  height: 0.6578947368421053}
- {id: 6, label: LEG_A, length: 0.21678469989947896, volume: 0.23940073997695158,
  height: 0.23752860411899318}
- {id: 7, label: HEAD, length: 0.08359895564149528, volume: 0.12343058167040699, height: 0.7631578947368421}
- {id: 8, label: ARM_A, length: 0.15657886653102804, volume: 0.08273184933584037,
  height: 0.8368421052631578}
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
