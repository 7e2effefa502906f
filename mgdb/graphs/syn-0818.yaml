id: syn-0818
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.15854459244497174, volume: 0.10162330442517233,
  height: 0.8222768222768223}
- {id: 1, label: LEG_B, length: 0.24658086169398816, volume: 0.24716477651767846,
  height: 0.2722829212190913}
- {id: 2, label: BODY, length: 0.07085867179347911, volume: 0.16911274182788524, height: 0.6747747747747748}
- {id: 3, label: UNLABELED, length: 0.011924400277135464, volume: 0.0036691127418278847,
  height: 0.7837837837837838}
- {id: 4, label: HEAD, length: 0.07854896005330343, volume: 0.11952412719590838, height: 0.8986486486486487}
- {id: 5, label: LEG_A, length: 0.24390818695759248, volume: 0.19979986657771845,
  height: 0.2594594594594594}
- {id: 6, label: ARM_A, length: 0.18963432677952963, volume: 0.1591060707138092, height: 0.7276182432432431}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
