id: syn-1665
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.22676979921892385, volume: 0.2558913934426229, height: 0.21705426356589144}
- {id: 1, label: ARM_B, length: 0.19206127480537585, volume: 0.09912909836065574,
  height: 0.796969696969697}
- {id: 2, label: BODY, length: 0.08186654345713627, volume: 0.20043545081967212, height: 0.5463458110516933}
- {id: 3, label: HEAD, length: 0.07930095517213981, volume: 0.10002561475409835, height: 0.8096590909090909}
- {id: 4, label: LOWBODY, length: 0.01676748922525833, volume: 0.012807377049180328,
  height: 0.4128787878787878}
- {id: 5, label: ARM_A, length: 0.1930131317685666, volume: 0.14754098360655737, height: 0.593276515151515}
- {id: 6, label: LEG_A, length: 0.2102208063525993, volume: 0.1841700819672131, height: 0.19852369852369844}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
