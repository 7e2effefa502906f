id: syn-1174
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18016137575255542, volume: 0.10704490915323961,
  height: 0.8220663265306123}
- {id: 1, label: LEG_B, length: 0.2317702097585733, volume: 0.2634556050737058, height: 0.2511904761904762}
- {id: 2, label: BODY, length: 0.04776805869929739, volume: 0.1084161810078848, height: 0.5811011904761905}
- {id: 3, label: HEAD, length: 0.10412758055496059, volume: 0.13001371271854645, height: 0.8203781512605043}
- {id: 4, label: LEG_A, length: 0.2460201097277386, volume: 0.2869386355845046, height: 0.2520913770913772}
- {id: 5, label: ARM_A, length: 0.19015266550687476, volume: 0.1041309564621186, height: 0.7746305418719214}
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
