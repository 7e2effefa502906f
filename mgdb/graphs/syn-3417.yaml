id: syn-3417
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1572770838063785, volume: 0.1127099765187549, height: 0.6375791695988738}
- {id: 1, label: LEG_B, length: 0.23061124011649625, volume: 0.24185682461316155,
  height: 0.33697199810156614}
- {id: 2, label: BODY, length: 0.07526837800229733, volume: 0.168462881570233, height: 0.5618247298919569}
- {id: 3, label: HEAD, length: 0.09559824693571997, volume: 0.12679872358359925, height: 0.7545649838882922}
- {id: 4, label: LEG_A, length: 0.24065734579529915, volume: 0.24257932446264074,
  height: 0.22569027611044418}
- {id: 5, label: ARM_A, length: 0.2005877053438088, volume: 0.10759226925161058, height: 0.8353557639271925}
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
