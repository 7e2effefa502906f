id: syn-2924
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+t_pose+head_on_shoulder_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: t_pose
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.19166355957924724, volume: 0.10469576034000207,
  height: 0.8817307692307692}
- {id: 1, label: LEG_B, length: 0.24890116941089535, volume: 0.2524100756711931, height: 0.2840277777777777}
- {id: 2, label: BODY, length: 0.07484423513260459, volume: 0.18803773193738985, height: 0.7187499999999999}
- {id: 3, label: HEAD_UPARM, length: 0.23568986646635742, volume: 0.21301959158287548,
  height: 0.9624999999999998}
- {id: 4, label: LEG_A, length: 0.2489011694108954, volume: 0.24183684046853943, height: 0.2840277777777777}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
