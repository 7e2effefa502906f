id: syn-1275
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.2097740270815084, volume: 0.22407967277254134, height: 0.4516358463726886}
- {id: 1, label: ARM_B, length: 0.18850563902328865, volume: 0.11026142628490129,
  height: 0.7732263513513514}
- {id: 2, label: BODY, length: 0.07530039207937496, volume: 0.14022763649297526, height: 0.6765765765765767}
- {id: 3, label: LOWBODY, length: 0.019791298201151858, volume: 0.02720967455095145,
  height: 0.5675675675675675}
- {id: 4, label: HEAD, length: 0.08630908570468875, volume: 0.12368842255024008, height: 0.897804054054054}
- {id: 5, label: ARM_A, length: 0.1921784156931066, volume: 0.15952338609283298, height: 0.725929054054054}
- {id: 6, label: LEG_A, length: 0.2281411422168808, volume: 0.21500978125555753, height: 0.2708988057825267}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
