id: syn-1935
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l+arm_raised_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
  left_arm_pose: arm_raised_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17566583862192595, volume: 0.09977632986482544,
  height: 0.6946182728410514}
- {id: 1, label: LEG_B, length: 0.2550327877708694, volume: 0.25770689487503645, height: 0.2165206508135169}
- {id: 2, label: BODY, length: 0.08034190212309543, volume: 0.17446270543615675, height: 0.5591755319148937}
- {id: 3, label: HEAD, length: 0.07731855639179958, volume: 0.12797821647379168, height: 0.7386968085106383}
- {id: 4, label: LEG_A, length: 0.21745101207996342, volume: 0.23738208693960905,
  height: 0.3711315280464217}
- {id: 5, label: ARM_A, length: 0.19418990301234618, volume: 0.10269376641058056,
  height: 0.8241725768321513}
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
