id: syn-4034
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1290
nodes:
- {id: 0, label: LEG_B, length: 0.19340747859542284, volume: 0.1747947250559841, height: 0.29006410256410253}
- {id: 1, label: LEG_A, length: 0.20803237858340942, volume: 0.18972381189350587,
  height: 0.24379764379764376}
- {id: 2, label: LOWBODY, length: 0.11320055349506541, volume: 0.2496889773575517,
  height: 0.5017094017094016}
- {id: 3, label: ARM_B, length: 0.16534301146021352, volume: 0.06842498133864147,
  height: 0.860989010989011}
- {id: 4, label: HEAD, length: 0.053141773696012064, volume: 0.08969893008210998,
  height: 0.8415384615384615}
- {id: 5, label: BODY, length: 0.026404723929117677, volume: 0.029360537447126155,
  height: 0.7692307692307692}
- {id: 6, label: LOWBODY, length: 0.04106766955217219, volume: 0.06444389151530233,
  height: 0.6915750915750916}
- {id: 7, label: ARM_A, length: 0.08740662450106523, volume: 0.07850211495396867,
  height: 0.698076923076923}
- {id: 8, label: LOWBODY, length: 0.04872234485142772, volume: 0.04093057974620553,
  height: 0.631908831908832}
- {id: 9, label: LOWARM_A, length: 0.0632734413360938, volume: 0.014431450609604381,
  height: 0.5507692307692307}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
