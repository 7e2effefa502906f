id: syn-2313
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17258354515914365, volume: 0.11204568253723281,
  height: 0.8371794871794873}
- {id: 1, label: LEG_B, length: 0.24759376659610596, volume: 0.2551122771818813, height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.07337035737803425, volume: 0.15294389999228336, height: 0.6666666666666669}
- {id: 3, label: UNLABELED, length: 0.01400294820500634, volume: 0.006790647426498958,
  height: 0.7692307692307692}
- {id: 4, label: HEAD, length: 0.09225290213865767, volume: 0.13542711628983717, height: 0.8910256410256411}
- {id: 5, label: LEG_A, length: 0.21936259115842263, volume: 0.23828999151169072,
  height: 0.4679487179487179}
- {id: 6, label: ARM_A, length: 0.18083388936462955, volume: 0.09939038506057567,
  height: 0.8445998445998446}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
