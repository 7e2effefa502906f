id: syn-2213
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17253736529066538, volume: 0.10845367027677498,
  height: 0.6345838069976}
- {id: 1, label: LOWBODY, length: 0.07680990243828001, volume: 0.17832430806257524,
  height: 0.5714285714285713}
- {id: 2, label: LEG_B, length: 0.248447672777335, volume: 0.24217809867629367, height: 0.3462410605267747}
- {id: 3, label: BODY, length: 0.021546192896496157, volume: 0.031287605294825514,
  height: 0.6749084249084248}
- {id: 4, label: LEG_A, length: 0.24073521982374704, volume: 0.23661251504211794,
  height: 0.23154859325072083}
- {id: 5, label: HEAD, length: 0.08226946628293459, volume: 0.12357099879663058, height: 0.7747252747252746}
- {id: 6, label: ARM_A, length: 0.15765418049054178, volume: 0.07957280385078219,
  height: 0.8461538461538461}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
