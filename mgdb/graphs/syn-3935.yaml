id: syn-3935
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2820
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2820
nodes:
- {id: 0, label: BODY_LEGS, length: 0.07731224865441, volume: 0.09332682688788582,
  height: 0.07894736842105264}
- {id: 1, label: LEG_A, length: 0.036255255050139344, volume: 0.027205075027449066,
  height: 0.17894736842105266}
- {id: 2, label: BODY_LEGS, length: 0.33718033386583246, volume: 0.5465414175918019,
  height: 0.5280435938330674}
- {id: 3, label: BODY, length: 0.03850227887809934, volume: 0.03891667683298768, height: 0.8678362573099414}
- {id: 4, label: ARM_A, length: 0.22797560483035545, volume: 0.10686836647553984,
  height: 0.7307852965747701}
- {id: 5, label: ARM_B, length: 0.18184971979465958, volume: 0.07563742832743688,
  height: 0.7170099160945843}
- {id: 6, label: HEAD, length: 0.10092455892650387, volume: 0.11150420885689886, height: 0.9284750337381916}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
