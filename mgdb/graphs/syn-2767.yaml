id: syn-2767
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together+rest+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
  left_arm_pose: rest
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.029376956429389534, volume: 0.000509268690160929,
  height: 0.7961847389558234}
- {id: 1, label: ARM_B, length: 0.22723422438964969, volume: 0.08983499694438786,
  height: 0.8237656508386488}
- {id: 2, label: BODY_LEGS, length: 0.42711008552497404, volume: 0.712772458749236,
  height: 0.36953528399311525}
- {id: 3, label: HEAD, length: 0.1059382258007178, volume: 0.103075982888572, height: 0.9029057406094968}
- {id: 4, label: ARM_A, length: 0.21034050785526895, volume: 0.0938072927276431, height: 0.7611876075731496}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
