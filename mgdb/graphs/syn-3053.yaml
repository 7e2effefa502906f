id: syn-3053
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1787776021003989, volume: 0.1167903654950287, height: 0.5880893300248138}
- {id: 1, label: LEG_B, length: 0.1490343204228975, volume: 0.08297157260887832, height: 0.1713527851458886}
- {id: 2, label: LEG_A, length: 0.08713567130336117, volume: 0.179106567707604, height: 0.40820512820512805}
- {id: 3, label: HEAD, length: 0.08430585200696233, volume: 0.1156000560145638, height: 0.8683760683760683}
- {id: 4, label: BODY, length: 0.07198132247049356, volume: 0.1667833636745554, height: 0.5932692307692308}
- {id: 5, label: LEG_A, length: 0.23933751709683046, volume: 0.2451337347710405, height: 0.24335664335664325}
- {id: 6, label: ARM_A, length: 0.18942771459905594, volume: 0.09361433972832937,
  height: 0.5863736263736262}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
