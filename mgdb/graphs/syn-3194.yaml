id: syn-3194
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose+knee_raised_r+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
  left_arm_pose: knee_raised_r
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1939108518025125, volume: 0.10260659936718397, height: 0.8439338750350238}
- {id: 1, label: LEG_B, length: 0.23737557522785452, volume: 0.24951032092813022,
  height: 0.2673334848829279}
- {id: 2, label: BODY, length: 0.08440719256393937, volume: 0.19504294108784093, height: 0.6753329105897274}
- {id: 3, label: HEAD, length: 0.07968331549139623, volume: 0.1172969715232786, height: 0.9082998661311914}
- {id: 4, label: LEG_A, length: 0.23737557522785452, volume: 0.23873738134699413,
  height: 0.26710616049102065}
- {id: 5, label: ARM_A, length: 0.16724748968644274, volume: 0.09680578574657225,
  height: 0.8242381289865344}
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
