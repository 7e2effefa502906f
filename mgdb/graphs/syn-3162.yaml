id: syn-3162
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19382887275507338, volume: 0.10455286964259232,
  height: 0.8436536845054637}
- {id: 1, label: LEG_B, length: 0.23623718230672297, volume: 0.24521726234613675,
  height: 0.2673334848829279}
- {id: 2, label: BODY, length: 0.07331439584223576, volume: 0.19538780958030552, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.08353159084780723, volume: 0.11589796826338425, height: 0.9023462270133165}
- {id: 4, label: LEG_A, length: 0.23623718230672297, volume: 0.2385436749221415, height: 0.26710616049102065}
- {id: 5, label: ARM_A, length: 0.17685077594143772, volume: 0.10040041524543972,
  height: 0.6945428773919208}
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
