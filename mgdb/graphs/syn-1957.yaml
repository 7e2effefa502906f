id: syn-1957
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20616554464812784, volume: 0.10287590981714893,
  height: 0.7916666666666667}
- {id: 1, label: LEG_A, length: 0.2366432926845422, volume: 0.2572341558672111, height: 0.22644667623146822}
- {id: 2, label: BODY, length: 0.06713825788118433, volume: 0.1603053435114504, height: 0.5371148459383754}
- {id: 3, label: HEAD, length: 0.0887054179746567, volume: 0.12000710101189418, height: 0.7785467128027684}
- {id: 4, label: LEG_A, length: 0.08623032004571948, volume: 0.1651872891887094, height: 0.36484593837535023}
- {id: 5, label: ARM_A, length: 0.17147331060977203, volume: 0.11494763003728031,
  height: 0.5278361344537814}
- {id: 6, label: LEG_B, length: 0.14364385615599756, volume: 0.0794425705663057, height: 0.14705882352941174}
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
- [4, 5]
- [4, 6]
- [5, 6]
