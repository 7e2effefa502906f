id: syn-0681
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18948119293926308, volume: 0.10508436190691882,
  height: 0.7756497948016415}
- {id: 1, label: LEG_B, length: 0.22351037136569926, volume: 0.24731061034990376,
  height: 0.3851744186046512}
- {id: 2, label: BODY, length: 0.0710373836151643, volume: 0.15762654286037822, height: 0.5764119601328903}
- {id: 3, label: HEAD, length: 0.08455800136030196, volume: 0.12365530517495188, height: 0.7609011627906976}
- {id: 4, label: LEG_A, length: 0.2584906175015695, volume: 0.26203148001358856, height: 0.22916666666666674}
- {id: 5, label: ARM_A, length: 0.1729224332180018, volume: 0.10429169969425887, height: 0.8313953488372091}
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
