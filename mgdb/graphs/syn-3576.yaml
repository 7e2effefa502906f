id: syn-3576
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17070308005380772, volume: 0.1129156999226605, height: 0.7391111111111109}
- {id: 1, label: LEG_B, length: 0.2520085152251411, volume: 0.2443333928252722, height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.0743948162105743, volume: 0.16372181569397348, height: 0.6208333333333332}
- {id: 3, label: HEAD, length: 0.09746037084122457, volume: 0.1277886846332322, height: 0.8726666666666665}
- {id: 4, label: LEG_A, length: 0.24180103409235396, volume: 0.2366589327146172, height: 0.2763888888888889}
- {id: 5, label: ARM_A, length: 0.16363218357689827, volume: 0.11458147421024453,
  height: 0.6706666666666665}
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
