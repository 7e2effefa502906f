id: syn-3510
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15605066909064497, volume: 0.1096451593469486, height: 0.7462277091906719}
- {id: 1, label: LEG_B, length: 0.22725515145653172, volume: 0.23983372492318816,
  height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.07354830238130602, volume: 0.17163684559310802, height: 0.6489197530864198}
- {id: 3, label: HEAD, length: 0.10170224753156096, volume: 0.12681486836556422, height: 0.8820987654320988}
- {id: 4, label: LEG_A, length: 0.24482553846607796, volume: 0.2386890776552804, height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.19661809107387834, volume: 0.11338032411591059,
  height: 0.8330084470435347}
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
