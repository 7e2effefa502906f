id: syn-2014
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16433979054282355, volume: 0.10929805928357633,
  height: 0.6982465100442629}
- {id: 1, label: HEAD, length: 0.08538725175695529, volume: 0.12484310128415566, height: 0.7800210674157302}
- {id: 2, label: BODY, length: 0.03973490405467732, volume: 0.08091146084773583, height: 0.6358848314606741}
- {id: 3, label: UNLABELED, length: 0.040566939636373825, volume: 0.002896591677126581,
  height: 0.5603932584269663}
- {id: 4, label: LEG_B, length: 0.20708502520641087, volume: 0.2331756300086898, height: 0.39249233912155257}
- {id: 5, label: ARM_A, length: 0.14889302780389402, volume: 0.08631843197837212,
  height: 0.8478130016051364}
- {id: 6, label: LOWBODY, length: 0.03487718975648554, volume: 0.03775224485854978,
  height: 0.5786516853932584}
- {id: 7, label: LOWBODY, length: 0.04198277102615055, volume: 0.0698078594187506,
  height: 0.550561797752809}
- {id: 8, label: LEG_A, length: 0.23713310021622908, volume: 0.25499662064304335,
  height: 0.2282441066314166}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 6]
- [4, 7]
- [4, 8]
- [6, 7]
- [7, 8]
