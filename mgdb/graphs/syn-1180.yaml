id: syn-1180
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18903918502365713, volume: 0.10184093588464677,
  height: 0.7850976828714222}
- {id: 1, label: BODY, length: 0.015207257800756145, volume: 0.012151990568604335,
  height: 0.7730829420970267}
- {id: 2, label: HEAD, length: 0.08968118861873335, volume: 0.1305885553641063, height: 0.8943661971830986}
- {id: 3, label: LOWBODY, length: 0.0445842616642641, volume: 0.08624285843837852,
  height: 0.6983568075117371}
- {id: 4, label: BODY_LEGS, length: 0.27704474073384583, volume: 0.3442459417792691,
  height: 0.31746478873239437}
- {id: 5, label: ARM_A, length: 0.18167630280325406, volume: 0.11009340709168405,
  height: 0.8483082402460742}
- {id: 6, label: LEG_A, length: 0.20276706335548925, volume: 0.21483631087331095,
  height: 0.4639839034205232}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
