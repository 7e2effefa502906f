id: syn-3039
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18283582030322804, volume: 0.10763968072976055,
  height: 0.8697205977907734}
- {id: 1, label: LEG_B, length: 0.20139546429347363, volume: 0.24218928164196124,
  height: 0.42328042328042326}
- {id: 2, label: BODY, length: 0.06541559610321698, volume: 0.16510832383124288, height: 0.6920842411038491}
- {id: 3, label: HEAD, length: 0.13676971863869622, volume: 0.13112884834663627, height: 0.9408903853348298}
- {id: 4, label: LEG_A, length: 0.23074758035815723, volume: 0.2505511212466743, height: 0.27440018634987184}
- {id: 5, label: ARM_A, length: 0.18283582030322804, volume: 0.10338274420372483,
  height: 0.8697205977907734}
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
