id: syn-1092
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.15223396261926872, volume: 0.11013295005389867,
  height: 0.6936041486603285}
- {id: 1, label: LOWBODY, length: 0.06990745169394272, volume: 0.1427416457060726,
  height: 0.5561797752808989}
- {id: 2, label: BODY, length: 0.02937587389177421, volume: 0.03871721164211282, height: 0.6516853932584269}
- {id: 3, label: LEG_B, length: 0.2638057294488867, volume: 0.2778476464247215, height: 0.23667224480038243}
- {id: 4, label: LEG_A, length: 0.21405555436714668, volume: 0.222601509162774, height: 0.37522176227084575}
- {id: 5, label: HEAD, length: 0.08572812597333641, volume: 0.12998562702120012, height: 0.7528089887640449}
- {id: 6, label: ARM_A, length: 0.18489330200564455, volume: 0.07797340998922025,
  height: 0.8370786516853931}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
