id: syn-1446
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18563541179259327, volume: 0.09365230392823161,
  height: 0.8548387096774193}
- {id: 1, label: LEG_B, length: 0.2582836477430895, volume: 0.26491776539350276, height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.07146239415036487, volume: 0.18907163245888267, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.08943466744895676, volume: 0.11472067418784829, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.2132117360217781, volume: 0.24561641973630552, height: 0.4687304565353346}
- {id: 5, label: ARM_A, length: 0.18197214284321742, volume: 0.09202120429522902,
  height: 0.8548387096774193}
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
