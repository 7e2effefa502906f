id: syn-3441
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.02621971781003843, volume: 0.001893708002443494,
  height: 0.8553345388788426}
- {id: 1, label: UNLABELED, length: 0.021649461670422757, volume: 0.0015271838729383014,
  height: 0.8713080168776371}
- {id: 2, label: ARM_B, length: 0.15587565960321015, volume: 0.10427611484422722,
  height: 0.8648548026805658}
- {id: 3, label: LEG_B, length: 0.21811843837986314, volume: 0.25565058032987165,
  height: 0.2815858609983281}
- {id: 4, label: BODY, length: 0.05373750924492837, volume: 0.1436774587660354, height: 0.6845180136319375}
- {id: 5, label: HEAD, length: 0.10253593582800238, volume: 0.14013439218081855, height: 0.9184810126582278}
- {id: 6, label: LEG_A, length: 0.21778420556249603, volume: 0.2452046426389737, height: 0.2815858609983281}
- {id: 7, label: ARM_A, length: 0.15620989242057734, volume: 0.104825901038485, height: 0.8644825018615041}
- {id: 8, label: UNLABELED, length: 0.021649461670422764, volume: 0.0009163103237629809,
  height: 0.8713080168776371}
- {id: 9, label: UNLABELED, length: 0.02621971781003843, volume: 0.001893708002443494,
  height: 0.8553345388788426}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
