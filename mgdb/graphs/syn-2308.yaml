id: syn-2308
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.21200514197300707, volume: 0.12072649572649573,
  height: 0.7360774818401936}
- {id: 1, label: LEG_B, length: 0.22565255441375878, volume: 0.25990028490028494,
  height: 0.28126431516262024}
- {id: 2, label: BODY, length: 0.06605295890501112, volume: 0.1311965811965812, height: 0.6186440677966103}
- {id: 3, label: LEG_A, length: 0.23848043069351982, volume: 0.2690883190883191, height: 0.28768956289027653}
- {id: 4, label: HEAD_UPARM, length: 0.2578089140147033, volume: 0.2190883190883191,
  height: 0.9235317303902251}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
