id: syn-1805
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17415717201332975, volume: 0.10822090653207801,
  height: 0.6035460992907802}
- {id: 1, label: LEG_B, length: 0.25689345776868056, volume: 0.25730369795205277,
  height: 0.2165206508135169}
- {id: 2, label: BODY, length: 0.0779910323345428, volume: 0.17266815490633794, height: 0.5591755319148937}
- {id: 3, label: HEAD, length: 0.07402003045482954, volume: 0.11957682228477141, height: 0.7386968085106383}
- {id: 4, label: LEG_A, length: 0.22126688277129986, volume: 0.23527128020964763,
  height: 0.3744218316373729}
- {id: 5, label: ARM_A, length: 0.19567142465731752, volume: 0.10695913811511208,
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
