id: syn-0618
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19222549162142458, volume: 0.16106194690265485,
  height: 0.7293482772934828}
- {id: 1, label: LEG_B, length: 0.24565636444861122, volume: 0.20929203539823005,
  height: 0.2564026206075044}
- {id: 2, label: UNLABELED, length: 0.01369565778386802, volume: 0.006415929203539822,
  height: 0.5753424657534246}
- {id: 3, label: BODY, length: 0.06274492952971139, volume: 0.13949115044247784, height: 0.6790606653620351}
- {id: 4, label: HEAD, length: 0.08184978997362488, volume: 0.11858407079646016, height: 0.896404109589041}
- {id: 5, label: LOWARM_A, length: 0.02326690034376459, volume: 0.03418141592920353,
  height: 0.5764840182648402}
- {id: 6, label: ARM_A, length: 0.18103045456444772, volume: 0.1529867256637168, height: 0.7385083713850837}
- {id: 7, label: LEG_A, length: 0.19953041173454758, volume: 0.1779867256637168, height: 0.44640711367459757}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
