id: syn-4031
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1380
nodes:
- {id: 0, label: ARM_B, length: 0.16073646766189326, volume: 0.08814589665653495,
  height: 0.8172043010752689}
- {id: 1, label: HEAD, length: 0.06971808926727442, volume: 0.1155015197568389, height: 0.833963850357293}
- {id: 2, label: LEG_A, length: 0.1937434938189778, volume: 0.19148936170212766, height: 0.3278688524590165}
- {id: 3, label: BODY, length: 0.014905198140578143, volume: 0.013424518743667678,
  height: 0.7231329690346083}
- {id: 4, label: LEG_A, length: 0.08541535149266039, volume: 0.19516210739614995,
  height: 0.444672131147541}
- {id: 5, label: LOWBODY, length: 0.04809968069663068, volume: 0.11360182370820668,
  height: 0.6300546448087432}
- {id: 6, label: LOWBODY, length: 0.014620578458219586, volume: 0.015324214792299897,
  height: 0.5264116575591986}
- {id: 7, label: ARM_A, length: 0.1911214408395521, volume: 0.1128419452887538, height: 0.6243559718969554}
- {id: 8, label: LOWBODY, length: 0.06066555864347299, volume: 0.05673758865248226,
  height: 0.5564663023679417}
- {id: 9, label: LEG_B, length: 0.16097414098074087, volume: 0.09777102330293819,
  height: 0.22056631892697467}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 9]
