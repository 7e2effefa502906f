id: syn-2438
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose+kick_r+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
  left_arm_pose: kick_r
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.15422246711236037, volume: 0.10526714091115481,
  height: 0.822029822029822}
- {id: 1, label: LEG_B, length: 0.24962602409798967, volume: 0.24542152262751624,
  height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.0688551524881105, volume: 0.16754956863932188, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09947627881382157, volume: 0.13462993794460418, height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.24962602409798967, volume: 0.2342969577720599, height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.17819405338972819, volume: 0.1128348721053428, height: 0.8092532467532466}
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
