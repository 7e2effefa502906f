id: syn-4248
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.17764317370983138, volume: 0.11001056524035922,
  height: 0.6474471830985915}
- {id: 1, label: BODY, length: 0.10041055097563001, volume: 0.21130480718436345, height: 0.6690140845070423}
- {id: 2, label: UNLABELED, length: 0.013957097376126095, volume: 0.006867406233491812,
  height: 0.8028169014084506}
- {id: 3, label: LEG_B, length: 0.23779861162416685, volume: 0.23177496038034864,
  height: 0.2506402048655569}
- {id: 4, label: HEAD, length: 0.0715139366381419, volume: 0.12031167459059693, height: 0.9084507042253522}
- {id: 5, label: LEG_A, length: 0.22374432530901978, volume: 0.23164289487585843,
  height: 0.29873980726464044}
- {id: 6, label: ARM_A, length: 0.17493230436708396, volume: 0.0880876914949815, height: 0.6736279747450219}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
