id: syn-3772
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_B, length: 0.1557508638260217, volume: 0.10813594232749743, height: 0.6794666666666666}
- {id: 1, label: LEG_B, length: 0.2686037047793751, volume: 0.2435633367662204, height: 0.26342592592592595}
- {id: 2, label: BODY, length: 0.08144811258672086, volume: 0.1320803295571576, height: 0.667008547008547}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1050975547026396, volume: 0.17996910401647787,
  height: 0.8859259259259259}
- {id: 4, label: LEG_A, length: 0.2813973979173311, volume: 0.24485066941297634, height: 0.2575056689342404}
- {id: 5, label: ARM_A, length: 0.10770236618791162, volume: 0.09140061791967045,
  height: 0.6815686274509805}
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
