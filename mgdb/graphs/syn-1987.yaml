id: syn-1987
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.17810540150886658, volume: 0.10441492478999805,
  height: 0.7690033783783784}
- {id: 1, label: LEG_B, length: 0.24553297416350972, volume: 0.2544442273881618, height: 0.27871621621621623}
- {id: 2, label: BODY, length: 0.06614681919174602, volume: 0.16761086149638604, height: 0.6767151767151767}
- {id: 3, label: HEAD, length: 0.08323319110663766, volume: 0.129517483883571, height: 0.8910969793322733}
- {id: 4, label: LEG_A, length: 0.24512129376373995, volume: 0.24340691541316664,
  height: 0.27871621621621623}
- {id: 5, label: ARM_A, length: 0.18186032026550003, volume: 0.10060558702871655,
  height: 0.8498498498498498}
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
