id: syn-0955
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1536646276667475, volume: 0.1090778614998206, height: 0.8573717948717949}
- {id: 1, label: BODY, length: 0.06695380574402687, volume: 0.13284894151417295, height: 0.6816239316239318}
- {id: 2, label: HEAD, length: 0.1510985435682293, volume: 0.14872622891998563, height: 0.9315134099616855}
- {id: 3, label: LEG_B, length: 0.25966944401718345, volume: 0.27834589163975604,
  height: 0.29255319148936165}
- {id: 4, label: ARM_A, length: 0.15030072488523943, volume: 0.10710441334768568,
  height: 0.856837606837607}
- {id: 5, label: LEG_A, length: 0.21831285411857332, volume: 0.2238966630785791, height: 0.4641812865497077}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
