id: syn-1189
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1439713927588406, volume: 0.09718234027279254, height: 0.8341995841995843}
- {id: 1, label: LEG_B, length: 0.20451096709197142, volume: 0.2290021536252692, height: 0.4512802275960172}
- {id: 2, label: BODY, length: 0.06475306899828026, volume: 0.036970567121320894,
  height: 0.7588357588357588}
- {id: 3, label: LOWBODY, length: 0.0627450007633643, volume: 0.1251794687724336,
  height: 0.6632016632016633}
- {id: 4, label: HEAD, length: 0.09507466004920982, volume: 0.1406137832017229, height: 0.8843843843843843}
- {id: 5, label: LEG_A, length: 0.2432529652667423, volume: 0.2770997846374731, height: 0.2846463484761356}
- {id: 6, label: ARM_A, length: 0.18569194507159129, volume: 0.0939519023689878, height: 0.8710073710073711}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
