id: syn-2798
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1951469460603215, volume: 0.1046416101868967, height: 0.798670465337132}
- {id: 1, label: LEG_B, length: 0.23654516490139163, volume: 0.2627849661121381, height: 0.21829710144927536}
- {id: 2, label: LOWBODY, length: 0.06344078718564948, volume: 0.16872047648387764,
  height: 0.528395061728395}
- {id: 3, label: LEG_A, length: 0.2455176493535029, volume: 0.25374820291641, height: 0.21799516908212557}
- {id: 4, label: BODY, length: 0.020509417808158105, volume: 0.026699527623742045,
  height: 0.6597222222222222}
- {id: 5, label: HEAD, length: 0.07029364822054851, volume: 0.10649003902238655, height: 0.7910493827160494}
- {id: 6, label: ARM_A, length: 0.16854638647042783, volume: 0.0769151776545492, height: 0.5431134259259259}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
