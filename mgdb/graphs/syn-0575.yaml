id: syn-0575
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16039266635622906, volume: 0.10124858115777524,
  height: 0.6212669683257918}
- {id: 1, label: LOWBODY, length: 0.07725083014121921, volume: 0.16640181611804766,
  height: 0.5823529411764706}
- {id: 2, label: BODY, length: 0.026176365921264575, volume: 0.030760499432463107,
  height: 0.6768627450980391}
- {id: 3, label: HEAD, length: 0.07986906984873235, volume: 0.11418842224744608, height: 0.7761689291101056}
- {id: 4, label: LEG_B, length: 0.27155088155935897, volume: 0.26106696935300794,
  height: 0.23186274509803928}
- {id: 5, label: ARM_A, length: 0.16267445478957296, volume: 0.0811577752553916, height: 0.8527903469079938}
- {id: 6, label: LEG_A, length: 0.22208573138362298, volume: 0.24517593643586832,
  height: 0.39167862266857967}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
