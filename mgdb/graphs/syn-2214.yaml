id: syn-2214
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1854503232064998, volume: 0.11992772717006699, height: 0.5793338578547075}
- {id: 1, label: LEG_B, length: 0.21692366587284506, volume: 0.23277873974252802,
  height: 0.22594850948509485}
- {id: 2, label: LOWBODY, length: 0.08217878072737518, volume: 0.1806067906346458,
  height: 0.5066056910569106}
- {id: 3, label: BODY, length: 0.029232542078719226, volume: 0.04577279229089814,
  height: 0.6333333333333333}
- {id: 4, label: LEG_A, length: 0.23033642230610235, volume: 0.22969208763080626,
  height: 0.22038327526132404}
- {id: 5, label: HEAD, length: 0.07559893198081874, volume: 0.12030414815930135, height: 0.7439024390243905}
- {id: 6, label: ARM_A, length: 0.18027933382763964, volume: 0.07091771437175336,
  height: 0.8357469512195123}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
