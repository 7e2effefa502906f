id: syn-4636
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_A, length: 0.14673512544450595, volume: 0.10193164933135214,
  height: 0.678714859437751}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.1252446387149962, volume: 0.23060921248142643,
  height: 0.8853413654618474}
- {id: 2, label: BODY_LEGS, length: 0.17554360952414813, volume: 0.3491084695393759,
  height: 0.6147791164658635}
- {id: 3, label: LEG_B, length: 0.285424280079764, volume: 0.15832095096582466, height: 0.21522453450164292}
- {id: 4, label: LEG_A, length: 0.26705234623658564, volume: 0.16002971768202082,
  height: 0.23493975903614459}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
