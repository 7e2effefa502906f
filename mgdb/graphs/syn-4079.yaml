id: syn-4079
topology: FULL+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 240
nodes:
- {id: 0, label: LEG_A, length: 0.07646486574294115, volume: 0.014964459408903853,
  height: 0.33040935672514615}
- {id: 1, label: LEG_B, length: 0.23970301184723986, volume: 0.08517271480234442,
  height: 0.15542763157894735}
- {id: 2, label: LEG_A, length: 0.07720884954737024, volume: 0.07394937024566654,
  height: 0.4088693957115008}
- {id: 3, label: FULL, length: 0.321080076055149, volume: 0.635116598079561, height: 0.7367351305091997}
- {id: 4, label: LEG_A, length: 0.10569823198375479, volume: 0.12245915949619654,
  height: 0.4009502923976607}
- {id: 5, label: LEG_B, length: 0.1798449648235451, volume: 0.0683376979673276, height: 0.2118421052631579}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
