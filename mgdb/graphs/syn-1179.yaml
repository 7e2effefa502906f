id: syn-1179
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18398729742867723, volume: 0.10709468572970056,
  height: 0.8150275735294118}
- {id: 1, label: LEG_B, length: 0.23257946752473668, volume: 0.21311033180469383,
  height: 0.27966314731020614}
- {id: 2, label: HEAD, length: 0.08904793613376362, volume: 0.13245211761532236, height: 0.8955882352941177}
- {id: 3, label: BODY, length: 0.08418069427242879, volume: 0.18721338009171837, height: 0.6630844645550529}
- {id: 4, label: LEG_A, length: 0.24213103786865164, volume: 0.25168599946048015,
  height: 0.2733426704014939}
- {id: 5, label: ARM_A, length: 0.1680735667717422, volume: 0.1084434852980847, height: 0.854716024340771}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
