id: syn-1540
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19267476459326674, volume: 0.0910195813639433, height: 0.753831417624521}
- {id: 1, label: LEG_B, length: 0.2457515278171214, volume: 0.24902093180283597, height: 0.22189614412651823}
- {id: 2, label: BODY, length: 0.09069125033118206, volume: 0.23484132343011482, height: 0.5806726266496381}
- {id: 3, label: HEAD, length: 0.06764278388225561, volume: 0.10925050641458475, height: 0.7750410509031198}
- {id: 4, label: ARM_A, length: 0.17983785040478228, volume: 0.09142471303173533,
  height: 0.8455037187288706}
- {id: 5, label: LEG_A, length: 0.223401822971392, volume: 0.224442943956786, height: 0.23505301612759505}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
