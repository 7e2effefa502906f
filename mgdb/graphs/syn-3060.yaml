id: syn-3060
topology: ARM*2+BODY+HEAD+LEG*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.022949444265114576, volume: 0.0005694760820045559,
  height: 0.4807692307692307}
- {id: 1, label: UNLABELED, length: 0.022949444265114586, volume: 0.0007118451025056949,
  height: 0.4807692307692307}
- {id: 2, label: UNLABELED, length: 0.01744491297468128, volume: 0.0014236902050113898,
  height: 0.5153846153846153}
- {id: 3, label: UNLABELED, length: 0.016308323213504335, volume: 0.001494874715261959,
  height: 0.5179487179487179}
- {id: 4, label: ARM_B, length: 0.14599772645991652, volume: 0.0958855353075171, height: 0.6969230769230766}
- {id: 5, label: LEG_B, length: 0.19930003050187944, volume: 0.2638809794988611, height: 0.2451770451770452}
- {id: 6, label: BODY, length: 0.05955550594908493, volume: 0.1658599088838269, height: 0.6003418803418802}
- {id: 7, label: HEAD, length: 0.0740997912200272, volume: 0.10841400911161732, height: 0.8683760683760683}
- {id: 8, label: LEG_A, length: 0.21242794475202917, volume: 0.26437927107061504,
  height: 0.2441724941724941}
- {id: 9, label: ARM_A, length: 0.14599772645991646, volume: 0.09382118451025057,
  height: 0.6969230769230769}
- {id: 10, label: UNLABELED, length: 0.01744491297468128, volume: 0.0011389521640091118,
  height: 0.5153846153846153}
- {id: 11, label: UNLABELED, length: 0.01637832051215245, volume: 0.0009965831435079728,
  height: 0.5179487179487179}
- {id: 12, label: UNLABELED, length: 0.027657536785152564, volume: 0.0010677676537585422,
  height: 0.48307692307692307}
- {id: 13, label: UNLABELED, length: 0.0214883796667451, volume: 0.00035592255125284746,
  height: 0.4807692307692307}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 7]
- [4, 9]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [9, 10]
- [9, 11]
- [10, 11]
- [11, 12]
- [11, 13]
- [12, 13]
