id: syn-3539
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18417679600752893, volume: 0.09969211822660097,
  height: 0.7037947037947037}
- {id: 1, label: LEG_B, length: 0.2499225174433133, volume: 0.2738916256157635, height: 0.22850297850297846}
- {id: 2, label: BODY, length: 0.06938260370885399, volume: 0.1485221674876847, height: 0.5658810325476992}
- {id: 3, label: HEAD, length: 0.08689551328012231, volume: 0.13442118226600985, height: 0.746943115364168}
- {id: 4, label: ARM_A, length: 0.2050496717318491, volume: 0.11120689655172412, height: 0.827190827190827}
- {id: 5, label: LEG_A, length: 0.20457289782833232, volume: 0.2322660098522167, height: 0.3834375501042167}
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
