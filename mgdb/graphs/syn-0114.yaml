id: syn-0114
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17806056609163323, volume: 0.10182531301855484,
  height: 0.7955043859649122}
- {id: 1, label: LEG_B, length: 0.24731357094785103, volume: 0.2597676874340021, height: 0.2442289935364727}
- {id: 2, label: BODY, length: 0.07395956505141164, volume: 0.18645346206064262, height: 0.5976608187134502}
- {id: 3, label: HEAD, length: 0.08286709879433794, volume: 0.10740684869512745, height: 0.8760233918128657}
- {id: 4, label: LEG_A, length: 0.2397386330231328, volume: 0.2454367174536129, height: 0.2442289935364727}
- {id: 5, label: ARM_A, length: 0.17806056609163323, volume: 0.09910997133806004,
  height: 0.7955043859649122}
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
