id: syn-1598
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.17281652929420346, volume: 0.08414872798434443,
  height: 0.7837837837837838}
- {id: 1, label: BODY, length: 0.011659350009523483, volume: 0.014537321778026281,
  height: 0.7972972972972973}
- {id: 2, label: HEAD, length: 0.08082088463150221, volume: 0.11881464914733018, height: 0.9054054054054055}
- {id: 3, label: LEG_B, length: 0.2368586519979142, volume: 0.24937098126922003, height: 0.2738554881412024}
- {id: 4, label: LOWBODY, length: 0.06795567185241633, volume: 0.19904948280682136,
  height: 0.6891891891891893}
- {id: 5, label: ARM_A, length: 0.19644520477008817, volume: 0.09658932065977076,
  height: 0.8575602629656681}
- {id: 6, label: LEG_A, length: 0.23344370744435217, volume: 0.237489516354487, height: 0.2738554881412024}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
