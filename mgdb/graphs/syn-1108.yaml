id: syn-1108
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.028518546671385377, volume: 0.000721240533717995,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.19055346584260188, volume: 0.10512080778939777,
  height: 0.8322440087145971}
- {id: 2, label: LEG_B, length: 0.21112614689968243, volume: 0.2261089073205914, height: 0.4122807017543861}
- {id: 3, label: BODY, length: 0.06786722094315606, volume: 0.14271547060944825, height: 0.6111111111111112}
- {id: 4, label: UNLABELED, length: 0.014259273335692726, volume: 0.006491164803461956,
  height: 0.7037037037037037}
- {id: 5, label: LEG_A, length: 0.25610662801672907, volume: 0.27785791561485756,
  height: 0.260047281323877}
- {id: 6, label: HEAD, length: 0.0904131603312097, volume: 0.13793725207356655, height: 0.8148148148148149}
- {id: 7, label: ARM_A, length: 0.14115555795954274, volume: 0.10304724125495852,
  height: 0.7616334283000952}
edges:
- [0, 1]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
