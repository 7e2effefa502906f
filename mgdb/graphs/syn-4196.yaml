id: syn-4196
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_A, length: 0.22773937832416116, volume: 0.20388607931860525,
  height: 0.3787393162393162}
- {id: 1, label: BODY, length: 0.10876933782608836, volume: 0.2881288261911099, height: 0.6728632478632479}
- {id: 2, label: LEG_B, length: 0.21483357622935448, volume: 0.18751663561352142,
  height: 0.2633061383061382}
- {id: 3, label: ARM_A, length: 0.16551964993994372, volume: 0.08743678466861858,
  height: 0.8099715099715098}
- {id: 4, label: UNLABELED, length: 0.01577680711633622, volume: 0.008916688847484696,
  height: 0.8091168091168092}
- {id: 5, label: HEAD, length: 0.07430535400366906, volume: 0.11565078520095821, height: 0.9160561660561658}
- {id: 6, label: ARM_B, length: 0.1930558965604469, volume: 0.10846420015970189, height: 0.8263736263736263}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
