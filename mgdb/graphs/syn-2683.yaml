id: syn-2683
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17093953034350315, volume: 0.09235239182318149,
  height: 0.7842881944444445}
- {id: 1, label: LEG_B, length: 0.22080232995739982, volume: 0.2580678634429802, height: 0.24575407608695646}
- {id: 2, label: LOWBODY, length: 0.07462892491338906, volume: 0.053751167375739345,
  height: 0.56201171875}
- {id: 3, label: BODY, length: 0.06209051485705296, volume: 0.147867593649476, height: 0.6098958333333333}
- {id: 4, label: HEAD, length: 0.07148703819816113, volume: 0.1100965030611186, height: 0.874080882352941}
- {id: 5, label: LEG_A, length: 0.22911213138699088, volume: 0.24665352288056447,
  height: 0.24541440217391297}
- {id: 6, label: ARM_A, length: 0.17093953034350315, volume: 0.09121095776693992,
  height: 0.7842881944444445}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
