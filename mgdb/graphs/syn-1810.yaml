id: syn-1810
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.23088324818616796, volume: 0.2603111432706222, height: 0.2263271162123386}
- {id: 1, label: ARM_B, length: 0.2048368012864293, volume: 0.10663892908827784, height: 0.7873608903020668}
- {id: 2, label: LOWBODY, length: 0.06433485247154742, volume: 0.16597322720694643,
  height: 0.5294117647058824}
- {id: 3, label: LEG_A, length: 0.2270725758273726, volume: 0.25732633863965265, height: 0.2212885154061625}
- {id: 4, label: BODY, length: 0.012271459424944469, volume: 0.013567293777134585,
  height: 0.6470588235294118}
- {id: 5, label: HEAD, length: 0.08379476639751324, volume: 0.1116136034732272, height: 0.7794117647058825}
- {id: 6, label: ARM_A, length: 0.17680629640602502, volume: 0.08456946454413893,
  height: 0.5877450980392157}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
