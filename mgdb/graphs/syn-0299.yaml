id: syn-0299
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.17855960993329334, volume: 0.10001522301720202,
  height: 0.796055796055796}
- {id: 1, label: LEG_B, length: 0.22741332597772598, volume: 0.2601613639823413, height: 0.2211779448621553}
- {id: 2, label: LOWBODY, length: 0.06098952130618567, volume: 0.06271883087227889,
  height: 0.48268398268398266}
- {id: 3, label: HEAD, length: 0.07529299517210992, volume: 0.10808342213426701, height: 0.7925925925925927}
- {id: 4, label: BODY, length: 0.06812042674415363, volume: 0.1382249961942457, height: 0.5481859410430838}
- {id: 5, label: LEG_A, length: 0.22053074202229714, volume: 0.24585172781245243,
  height: 0.2211779448621553}
- {id: 6, label: ARM_A, length: 0.1690933788442344, volume: 0.08494443598721267, height: 0.69890873015873}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
