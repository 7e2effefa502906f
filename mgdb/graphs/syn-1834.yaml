id: syn-1834
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1789106151868407, volume: 0.1079561973059405, height: 0.8086325439266616}
- {id: 1, label: LEG_B, length: 0.25851145716980295, volume: 0.25748619052233745,
  height: 0.2643239113827349}
- {id: 2, label: BODY, length: 0.07837292223955723, volume: 0.17249733501308268, height: 0.6826298701298701}
- {id: 3, label: HEAD, length: 0.0745618583828183, volume: 0.1186161449752883, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.22082052298520666, volume: 0.2355848434925865, height: 0.45306965761511214}
- {id: 5, label: ARM_A, length: 0.18882262403577413, volume: 0.10785928869076462,
  height: 0.8051948051948051}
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
