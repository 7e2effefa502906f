id: syn-3028
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.18165998290499255, volume: 0.1109412034559217, height: 0.7503765060240964}
- {id: 1, label: LEG_B, length: 0.22541291574420375, volume: 0.2406911843413105, height: 0.46865723764623707}
- {id: 2, label: BODY, length: 0.07717065054028958, volume: 0.16690878507531157, height: 0.6869832270257502}
- {id: 3, label: HEAD, length: 0.07923279255902844, volume: 0.11675204526339936, height: 0.9029057406094968}
- {id: 4, label: ARM_A, length: 0.18184675486186735, volume: 0.10727119810383057,
  height: 0.7458926615553121}
- {id: 5, label: LEG_A, length: 0.2546769033896184, volume: 0.25743558376022635, height: 0.26786390846404484}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
