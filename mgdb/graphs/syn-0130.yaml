id: syn-0130
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16617520025597596, volume: 0.09225547670472076,
  height: 0.799094510469723}
- {id: 1, label: LEG_B, length: 0.23317339927730502, volume: 0.2628818265967294, height: 0.24538319482917814}
- {id: 2, label: LOWBODY, length: 0.06418188393899121, volume: 0.051064486269669855,
  height: 0.527046783625731}
- {id: 3, label: BODY, length: 0.06700748578813791, volume: 0.1511879049676026, height: 0.6058897243107769}
- {id: 4, label: HEAD, length: 0.07639444199873907, volume: 0.10413452638074668, height: 0.8760233918128657}
- {id: 5, label: LEG_A, length: 0.22611648873875564, volume: 0.24946004319654425,
  height: 0.24538319482917814}
- {id: 6, label: ARM_A, length: 0.16695110000209512, volume: 0.08901573588398642,
  height: 0.7987938596491229}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
