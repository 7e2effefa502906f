id: syn-3551
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18084734062208566, volume: 0.11729061675065994,
  height: 0.8484464172479391}
- {id: 1, label: LEG_B, length: 0.23016697951425563, volume: 0.24736021118310536,
  height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.06977291115470705, volume: 0.1697264218862491, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.07942100089647053, volume: 0.1261699064074874, height: 0.8969210174029452}
- {id: 4, label: LEG_A, length: 0.22981013069091746, volume: 0.23770098392128627,
  height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.16365009324183827, volume: 0.10043196544276459,
  height: 0.8468419131069734}
- {id: 6, label: UNLABELED, length: 0.018542468971935896, volume: 0.0005999520038396929,
  height: 0.8509036144578312}
- {id: 7, label: UNLABELED, length: 0.0277890749077894, volume: 0.0007199424046076314,
  height: 0.8240963855421687}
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
- [5, 7]
- [6, 7]
