id: syn-0971
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1925183098427556, volume: 0.10396825396825396, height: 0.8180392156862745}
- {id: 1, label: BODY, length: 0.07939219851834929, volume: 0.19400352733686066, height: 0.5808333333333333}
- {id: 2, label: HEAD, length: 0.07075270741478167, volume: 0.11957671957671956, height: 0.7991111111111112}
- {id: 3, label: LEG_B, length: 0.24667128692945073, volume: 0.25388007054673717,
  height: 0.2386991869918699}
- {id: 4, label: ARM_A, length: 0.18062014996575868, volume: 0.10564373897707231,
  height: 0.636}
- {id: 5, label: LEG_A, length: 0.23004534732890397, volume: 0.22292768959435624,
  height: 0.2513821138211382}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
